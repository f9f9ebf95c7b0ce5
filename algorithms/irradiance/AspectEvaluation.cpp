#include "irradiance/AspectEvaluation.h"

#include <cmath>

#include "irradiance/Lambert.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

struct Plane {
  Vec3 normal;
  double offset;  // normal · p = offset
};

Plane planeThrough(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  return {n, dot(n, a)};
}

/// The point common to three planes (Cramer's rule).
Vec3 meet(const Plane& p, const Plane& q, const Plane& r) {
  const Vec3 qr = cross(q.normal, r.normal), rp = cross(r.normal, p.normal), pq = cross(p.normal, q.normal);
  return (qr * p.offset + rp * q.offset + pq * r.offset) / dot(p.normal, qr);
}

/// Where the line a → b meets the plane.
Vec3 meetLine(const Plane& plane, const Vec3& a, const Vec3& b) {
  const double t = (plane.offset - dot(plane.normal, a)) / dot(plane.normal, b - a);
  return a + (b - a) * t;
}

}  // namespace

std::vector<std::vector<Vec3>> rebuildAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                             const Vec3& normal) {
  const PolygonPlane lightPlane = polygonPlane(light.polygon);
  const Plane emitter{lightPlane.normal, dot(lightPlane.normal, lightPlane.centroid)};
  const Plane horizon{normal, dot(normal, x)};
  const std::size_t n = light.polygon.size();
  auto lightEdge = [&](int a) { return std::make_pair(light.polygon[a], light.polygon[(a + 1) % n]); };
  std::vector<std::vector<Vec3>> loops;
  for (const RegionLoop& loop : aspect.loops) {
    std::vector<Vec3> rebuilt;
    for (const RegionVertexLabel& label : loop.labels) {
      const auto& f = label.features;
      const std::size_t needed = label.kind == RegionVertexLabel::Kind::OccluderVertex              ? 1
                                 : label.kind == RegionVertexLabel::Kind::OccluderEdgeCrossing      ? 4
                                 : label.kind == RegionVertexLabel::Kind::LightEdgeOccluderEdge ||
                                         label.kind == RegionVertexLabel::Kind::HorizonOccluderEdge ? 2
                                                                                                    : 0;
      if (f.size() < needed) {  // a label the reference could not name: no value, visibly
        const double nan = std::nan("");
        rebuilt.push_back({nan, nan, nan});
        continue;
      }
      switch (label.kind) {
        case RegionVertexLabel::Kind::LightVertex:
          rebuilt.push_back(light.polygon[label.a]);
          break;
        case RegionVertexLabel::Kind::HorizonVertex: {
          const auto [a, b] = lightEdge(label.a);
          rebuilt.push_back(meetLine(horizon, a, b));
          break;
        }
        case RegionVertexLabel::Kind::LightEdgeOccluderEdge: {
          const auto [a, b] = lightEdge(label.a);
          rebuilt.push_back(meetLine(planeThrough(x, f[0], f[1]), a, b));
          break;
        }
        case RegionVertexLabel::Kind::HorizonOccluderEdge:
          rebuilt.push_back(meet(emitter, horizon, planeThrough(x, f[0], f[1])));
          break;
        case RegionVertexLabel::Kind::OccluderVertex:
          rebuilt.push_back(meetLine(emitter, x, f[0]));
          break;
        case RegionVertexLabel::Kind::OccluderEdgeCrossing:
          rebuilt.push_back(meet(emitter, planeThrough(x, f[0], f[1]), planeThrough(x, f[2], f[3])));
          break;
      }
    }
    loops.push_back(std::move(rebuilt));
  }
  return loops;
}

double evaluateAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x, const Vec3& normal) {
  double factor = 0.0;
  for (const auto& loop : rebuildAspect(aspect, light, x, normal)) factor += lambertLoopFactor(x, normal, loop);
  return light.radiance * std::fabs(factor);
}

}  // namespace penumbra
