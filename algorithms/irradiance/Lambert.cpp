#include "irradiance/Lambert.h"

#include <cmath>

namespace penumbra {

double lambertLoopFactor(const Vec3& x, const Vec3& normal, const std::vector<Vec3>& loop) {
  const std::size_t count = loop.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 r0 = loop[i] - x;
    const Vec3 r1 = loop[(i + 1) % count] - x;
    const Vec3 c = cross(r0, r1);
    const double length = norm(c);
    if (length == 0.0) continue;  // a zero-length or radial edge subtends no angle
    sum += std::atan2(length, dot(r0, r1)) * dot(normal, c) / length;
  }
  return 0.5 * sum;
}

double unoccludedPolygonFactor(const Vec3& x, const Vec3& normal, const std::vector<Vec3>& polygon) {
  // Sutherland–Hodgman against x's tangent plane: only the part in front emits onto x.
  std::vector<Vec3> clipped;
  const std::size_t count = polygon.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % count];
    const double da = dot(normal, a - x);
    const double db = dot(normal, b - x);
    if (da >= 0.0) clipped.push_back(a);
    if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
      clipped.push_back(a + (b - a) * (da / (da - db)));
    }
  }
  if (clipped.size() < 3) return 0.0;
  return std::fabs(lambertLoopFactor(x, normal, clipped));
}

}  // namespace penumbra
