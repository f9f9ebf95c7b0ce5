#pragma once
// The one header of exact geometry typedefs. Topology is decided with exact
// predicates; the reference path also constructs exactly (Epeck), so a
// projected vertex is the true rational point and labels compare exactly.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <limits>
#include <optional>

#include "geometry/Vec3.h"

namespace penumbra {

/// Exact constructions (lazy, filtered): the reference path and labels.
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
/// Exact predicates on double input: validation and classification.
using FilteredKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

using ExactFT = ExactKernel::FT;
using ExactPoint3 = ExactKernel::Point_3;
using ExactVector3 = ExactKernel::Vector_3;
using ExactPlane3 = ExactKernel::Plane_3;
using ExactSegment3 = ExactKernel::Segment_3;
using ExactPoint2 = ExactKernel::Point_2;
using ExactSegment2 = ExactKernel::Segment_2;

inline ExactPoint3 toExact(const Vec3& v) { return ExactPoint3(v.x, v.y, v.z); }
inline Vec3 toVec3(const ExactPoint3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
/// The point rounded to doubles from its exact value. toVec3 of a lazy point
/// gives its interval's midpoint until something asks for the exact value,
/// and the nearest doubles after: a few ulps that depend on what else was
/// evaluated before. Where those ulps decide something (the point a sliver's
/// aspect is solved at), this one is the same whatever the history.
inline Vec3 roundedExactly(const ExactPoint3& p) {
  return {CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y())), CGAL::to_double(CGAL::exact(p.z()))};
}
/// Doubles within 1e-12 of the largest coordinate of the exact value, from
/// the lazy intervals alone where they are that tight; toVec3 (which asks
/// for the exact value where they are not, a costly evaluation) otherwise.
/// For conservative double filters with margins far above that.
template <class Lazy>
Vec3 nearDoubles(const Lazy& p) {
  const auto& approx = p.approx();
  double mid[3], width = 0.0, largest = 0.0;
  for (int i = 0; i < 3; ++i) {
    const auto& c = approx[i];
    mid[i] = 0.5 * c.inf() + 0.5 * c.sup();
    width = std::fmax(width, c.sup() - c.inf());
    largest = std::fmax(largest, std::fabs(mid[i]));
  }
  if (width <= 1e-12 * largest && std::isfinite(largest)) return {mid[0], mid[1], mid[2]};
  return {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
}
/// Whether the point is exactly a triple of doubles (its intervals are
/// points: an input vertex, or a construction that happened to round to one).
inline bool isPlainDouble(const ExactPoint3& p) {
  const auto& approx = p.approx();
  for (int i = 0; i < 3; ++i)
    if (!(approx[i].inf() == approx[i].sup())) return false;
  return true;
}
inline FilteredKernel::Point_3 toFiltered(const Vec3& v) { return {v.x, v.y, v.z}; }

/// a == b, with exact values asked for only where the intervals cannot
/// tell. CGAL's Equal_2 turns its x comparison into a bool before it looks
/// at y, so points with overlapping x intervals and apart in y (the ends of
/// a projected edge parallel to a chart axis: common under axis-aligned
/// occluders) cost an exact evaluation of both.
inline bool samePoint(const ExactPoint2& a, const ExactPoint2& b) {
  const auto &p = a.approx(), &q = b.approx();
  if (CGAL::certainly(p.x() != q.x()) || CGAL::certainly(p.y() != q.y())) return false;
  return a == b;
}

/// A plane's sign at double points where doubles decide it, else nothing:
/// a cheap first look before an exact evaluation that would build a lazy
/// DAG. The coefficients are the midpoints of the plane's intervals; the
/// bound adds their radii and the rounding of the four-term sum (at most
/// 4.5e-16 of its terms' magnitudes; twice that is used).
class PlaneSignFilter {
 public:
  explicit PlaneSignFilter(const ExactPlane3& plane) : PlaneSignFilter(plane.a(), plane.b(), plane.c(), plane.d()) {}
  /// The plane a x + b y + c z + d = 0.
  PlaneSignFilter(const ExactFT& a, const ExactFT& b, const ExactFT& c, const ExactFT& d) {
    set(0, a);
    set(1, b);
    set(2, c);
    set(3, d);
  }
  std::optional<CGAL::Sign> at(const Vec3& p) const {
    const double terms[4] = {mid_[0] * p.x, mid_[1] * p.y, mid_[2] * p.z, mid_[3]};
    const double value = terms[0] + terms[1] + terms[2] + terms[3];
    const double bound = (radius_[0] * std::fabs(p.x) + radius_[1] * std::fabs(p.y) + radius_[2] * std::fabs(p.z) +
                          radius_[3]) * (1 + 1e-15) +
                         1e-15 * (std::fabs(terms[0]) + std::fabs(terms[1]) + std::fabs(terms[2]) + std::fabs(terms[3]));
    if (value > bound) return CGAL::POSITIVE;
    if (value < -bound) return CGAL::NEGATIVE;
    return std::nullopt;
  }

 private:
  void set(int i, const ExactFT& x) {
    const std::pair<double, double> interval = CGAL::to_interval(x);
    mid_[i] = 0.5 * interval.first + 0.5 * interval.second;
    // The midpoint's distance to either end, rounded up.
    radius_[i] = std::fmax(interval.second - mid_[i], mid_[i] - interval.first) * (1 + 1e-15) +
                 std::numeric_limits<double>::denorm_min();
    if (!std::isfinite(mid_[i]) || !std::isfinite(radius_[i])) radius_[i] = HUGE_VAL;
  }
  double mid_[4] = {0, 0, 0, 0}, radius_[4] = {0, 0, 0, 0};
};

}  // namespace penumbra
