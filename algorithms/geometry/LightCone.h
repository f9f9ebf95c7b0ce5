#pragma once
// The lines from a convex light polygon through a point W, as half-spaces in
// doubles: the pyramid between the light and W (hull of the light and W)
// and the cone beyond W (the points W hides from some light point). A
// critical line through the light, W and a point x of an edge E puts x in
// one of the two, so a segment meeting neither pairs with W in no EV event.
// The tests only say yes too often: every plane is widened by a margin far
// above the rounding of its double evaluation.

#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

class LightCone {
 public:
  /// `light`: the light's vertices (convex, in order); `margin`: metres.
  /// W too near the light's plane for its side planes to mean anything
  /// makes a degenerate cone, which meets everything.
  LightCone(const std::vector<Vec3>& light, const Vec3& w, double margin);

  bool degenerate() const { return degenerate_; }
  /// Whether segment a–b may meet the pyramid between the light and W.
  bool mayMeetPyramid(const Vec3& a, const Vec3& b) const;
  /// Whether segment a–b may meet the cone beyond W (W included).
  bool mayMeetBeyond(const Vec3& a, const Vec3& b) const;

 private:
  struct HalfSpace {
    Vec3 normal;  ///< unit
    double offset;  ///< inside: dot(normal, x) + offset >= -margin
  };
  /// Liang–Barsky clipping of a–b by the half-spaces (sign +1: as stated,
  /// -1: their complements' closures).
  bool mayMeet(const Vec3& a, const Vec3& b, double sign, bool withLightPlane) const;

  std::vector<HalfSpace> sides_;  ///< through W and each light edge, the light inside
  HalfSpace lightPlane_{};        ///< the light's plane, W's side inside
  double margin_ = 0.0;
  bool degenerate_ = false;
};

}  // namespace penumbra
