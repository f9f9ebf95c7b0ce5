#pragma once
// An exact plane with a 2D chart on it. The plane has double coefficients
// (a unit normal and an offset from a point), the chart drops the normal's
// dominant axis, and lifting solves the plane equation exactly, so a chart
// point and its lift name the same rational point: 2D work on a receiver or
// a light and 3D work in space agree without rounding.

#include "geometry/Kernel.h"

namespace penumbra {

/// a·x + b·y + c·z + d, evaluated exactly.
struct ExactAffine {
  ExactFT a, b, c, d;
  ExactFT operator()(const ExactPoint3& q) const { return a * q.x() + b * q.y() + c * q.z() + d; }
};

/// The plane through `point` with normal `normal` (positive on its side).
ExactAffine planeThrough(const Vec3& normal, const Vec3& point);

inline ExactAffine affineOf(const ExactPlane3& plane) {
  return {plane.a(), plane.b(), plane.c(), plane.d()};
}

/// a + t (b − a), exactly.
ExactPoint3 lerp(const ExactPoint3& a, const ExactPoint3& b, const ExactFT& t);

class PlaneChart {
 public:
  PlaneChart() = default;
  /// The plane through `point` with unit normal `normal` (front = positive).
  PlaneChart(const Vec3& normal, const Vec3& point);
  /// An exact plane given by its coefficients (e.g. through three exact
  /// points); the chart drops the axis of its largest coefficient.
  explicit PlaneChart(const ExactAffine& plane);

  const ExactAffine& plane() const { return plane_; }
  int droppedAxis() const { return axis_; }
  /// True when the chart keeps orientation: counter-clockwise about the
  /// normal in 3D is counter-clockwise in the chart.
  bool preservesOrientation() const { return preserves_; }

  ExactPoint2 toChart(const ExactPoint3& q) const;
  ExactPoint2 toChart(const Vec3& q) const { return toChart(toExact(q)); }
  ExactPoint3 lift(const ExactFT& u, const ExactFT& v) const;
  ExactPoint3 lift(const ExactPoint2& q) const { return lift(q.x(), q.y()); }
  /// The lift in doubles, from q's intervals and the plane's rounded
  /// coefficients (a few ulps off: for boxes and filters with margins),
  /// without building exact numbers.
  Vec3 liftApprox(const ExactPoint2& q) const;
  /// The point where the line through `from` and `through` meets the plane;
  /// the line must not be parallel to it.
  ExactPoint3 intersectLine(const ExactPoint3& from, const ExactPoint3& through) const;

 private:
  ExactAffine plane_{0, 0, 1, 0};
  double rounded_[4] = {0, 0, 1, 0};  ///< plane_'s coefficients as doubles
  int axis_ = 2;
  bool preserves_ = true;
};

}  // namespace penumbra
