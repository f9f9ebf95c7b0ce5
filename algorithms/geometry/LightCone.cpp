#include "geometry/LightCone.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

LightCone::LightCone(const std::vector<Vec3>& light, const Vec3& w, double margin) : margin_(margin) {
  const std::size_t n = light.size();
  Vec3 centroid{0, 0, 0};
  for (const Vec3& v : light) centroid = centroid + v;
  centroid = centroid / static_cast<double>(std::max<std::size_t>(n, 1));
  // Newell's normal of the light, towards W.
  Vec3 normal{0, 0, 0};
  for (std::size_t k = 0; k < n; ++k) normal = normal + cross(light[k], light[(k + 1) % n]);
  const double length = norm(normal);
  if (n < 3 || !(length > 0) || !isFinite(w)) {
    degenerate_ = true;
    return;
  }
  normal = normal / length;
  double height = dot(normal, w - centroid);
  if (height < 0) {
    normal = normal * -1.0;
    height = -height;
  }
  double size = 0.0;
  for (const Vec3& v : light) size = std::fmax(size, norm(v - centroid));
  // Side planes through W and an edge turn with W's height: below about a
  // millionth of the light's size their doubles are no longer planes to trust.
  if (!(height > 1e-6 * std::fmax(size, margin))) {
    degenerate_ = true;
    return;
  }
  lightPlane_ = {normal, -dot(normal, centroid)};
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& p = light[k];
    const Vec3& q = light[(k + 1) % n];
    Vec3 m = cross(q - p, w - p);
    const double ml = norm(m);
    if (!(ml > 0)) {
      degenerate_ = true;
      return;
    }
    m = m / ml;
    if (dot(m, centroid - p) < 0) m = m * -1.0;
    sides_.push_back({m, -dot(m, w)});
  }
}

bool LightCone::mayMeet(const Vec3& a, const Vec3& b, double sign, bool withLightPlane) const {
  double t0 = 0.0, t1 = 1.0;
  auto clip = [&](const HalfSpace& h, double s) {
    const double fa = s * (dot(h.normal, a) + h.offset) + margin_;
    const double fb = s * (dot(h.normal, b) + h.offset) + margin_;
    if (fa < 0 && fb < 0) return false;
    if (fa < 0) t0 = std::fmax(t0, fa / (fa - fb));
    else if (fb < 0) t1 = std::fmin(t1, fa / (fa - fb));
    return t0 <= t1;
  };
  for (const HalfSpace& h : sides_)
    if (!clip(h, sign)) return false;
  return !withLightPlane || clip(lightPlane_, 1.0);
}

bool LightCone::mayMeetPyramid(const Vec3& a, const Vec3& b) const {
  return degenerate_ || mayMeet(a, b, 1.0, true);
}

bool LightCone::mayMeetBeyond(const Vec3& a, const Vec3& b) const {
  return degenerate_ || mayMeet(a, b, -1.0, false);
}

}  // namespace penumbra
