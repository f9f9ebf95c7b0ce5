#include "irradiance/AspectEvaluation.h"

#include <algorithm>
#include <cmath>

#include "irradiance/Lambert.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

/// The smallest sine a checked evaluation accepts (Conditioning): vertices
/// then within about 1e-10 of the scene's size.
constexpr double kWorstSine = 1e-6;

struct Plane {
  Vec3 normal;
  double offset;  // normal · p = offset
};

Plane planeThrough(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  return {n, dot(n, a)};
}

/// How well a construction is determined: the sine of the angle it hinges
/// on (1 for perpendicular planes, 0 where they are parallel). A vertex built
/// in doubles is off by about ε / sine of the scene's size.
struct Conditioning {
  double worst = 1.0;
  void note(double sine) { worst = std::min(worst, std::isfinite(sine) ? sine : 0.0); }
};

double sineOf(const Vec3& a, const Vec3& b) {
  const double na = norm(a), nb = norm(b);
  return na > 0 && nb > 0 ? norm(cross(a, b)) / (na * nb) : 0.0;
}

/// Lambert's term of an edge that x sees across more than 90° weighs the
/// normal of the plane through x and the edge by nearly π; x close to the
/// edge (a point a hair in front of the light's plane) leaves that plane to
/// the rounding of the edge's ends: noted as the sine the edge subtends.
void noteLambertEdges(const std::vector<Vec3>& loop, const Vec3& x, Conditioning& c) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3 r0 = loop[i] - x, r1 = loop[(i + 1) % loop.size()] - x;
    if (dot(r0, r1) < 0) c.note(sineOf(r0, r1));
  }
}

/// The plane through x and the line f0 f1, noting how far from the line x is.
Plane planeThrough(const Vec3& x, const Vec3& f0, const Vec3& f1, Conditioning& c) {
  c.note(sineOf(f0 - x, f1 - x));
  return planeThrough(x, f0, f1);
}

/// The point common to three planes (Cramer's rule).
Vec3 meet(const Plane& p, const Plane& q, const Plane& r, Conditioning& c) {
  const Vec3 qr = cross(q.normal, r.normal), rp = cross(r.normal, p.normal), pq = cross(p.normal, q.normal);
  const double det = dot(p.normal, qr);
  c.note(std::fabs(det) / (norm(p.normal) * norm(q.normal) * norm(r.normal)));
  return (qr * p.offset + rp * q.offset + pq * r.offset) / det;
}

/// Where the line a → b meets the plane.
Vec3 meetLine(const Plane& plane, const Vec3& a, const Vec3& b, Conditioning& c) {
  const double along = dot(plane.normal, b - a);
  c.note(std::fabs(along) / (norm(plane.normal) * norm(b - a)));
  const double t = (plane.offset - dot(plane.normal, a)) / along;
  return a + (b - a) * t;
}

std::vector<std::vector<Vec3>> rebuild(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                       const Vec3& normal, Conditioning& c);

}  // namespace

std::vector<std::vector<Vec3>> rebuildAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                             const Vec3& normal) {
  Conditioning ignored;
  return rebuild(aspect, light, x, normal, ignored);
}

namespace {

std::vector<std::vector<Vec3>> rebuild(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                       const Vec3& normal, Conditioning& c) {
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
          rebuilt.push_back(meetLine(horizon, a, b, c));
          break;
        }
        case RegionVertexLabel::Kind::LightEdgeOccluderEdge: {
          const auto [a, b] = lightEdge(label.a);
          rebuilt.push_back(meetLine(planeThrough(x, f[0], f[1], c), a, b, c));
          break;
        }
        case RegionVertexLabel::Kind::HorizonOccluderEdge:
          rebuilt.push_back(meet(emitter, horizon, planeThrough(x, f[0], f[1], c), c));
          break;
        case RegionVertexLabel::Kind::OccluderVertex:
          rebuilt.push_back(meetLine(emitter, x, f[0], c));
          break;
        case RegionVertexLabel::Kind::OccluderEdgeCrossing:
          rebuilt.push_back(meet(emitter, planeThrough(x, f[0], f[1], c), planeThrough(x, f[2], f[3], c), c));
          break;
      }
    }
    loops.push_back(std::move(rebuilt));
  }
  return loops;
}

}  // namespace

double evaluateAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x, const Vec3& normal) {
  double factor = 0.0;
  for (const auto& loop : rebuildAspect(aspect, light, x, normal)) factor += lambertLoopFactor(x, normal, loop);
  return light.radiance * std::fabs(factor);
}

namespace {

/// Twice the signed area of a loop seen along `axis` (the light's normal).
double signedArea(const std::vector<Vec3>& loop, const Vec3& axis) {
  Vec3 sum;
  for (std::size_t i = 0; i < loop.size(); ++i) sum += cross(loop[i], loop[(i + 1) % loop.size()]);
  return dot(sum, axis);
}

/// Whether segments ab and cd cross, each end of one further than `slack`
/// (a length) from the other's line.
bool properlyCross(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& axis, double slack) {
  auto side = [&](const Vec3& p, const Vec3& q, const Vec3& r) {
    const double s = dot(cross(q - p, r - p), axis);
    return std::fabs(s) > slack * norm(q - p) ? s : 0.0;
  };
  const double d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// How far a rebuilt loop may fold over itself and still count as the
/// aspect: not at all inside a face; at a point of the face's closure (a
/// mesh vertex) an edge of the loop collapses, its neighbours meet end to
/// end, and the rounding of the rebuilt vertices (1e-12 of the light's size
/// and more, from chained constructions) makes them cross or the loop turn
/// over by nothing. A fold within 1e-10 of the light's diameter changes the
/// value by less than that relative.
struct FoldSlack {
  double length = 0.0;  ///< a crossing's ends this near the other line are on it
  double area = 0.0;    ///< a loop with less than this (twice signed) area has none
};

FoldSlack foldSlack(AspectPoint where, const Light& light) {
  if (where == AspectPoint::Interior) return {};
  double diameter = 0.0;
  for (const Vec3& a : light.polygon)
    for (const Vec3& b : light.polygon) diameter = std::max(diameter, norm(b - a));
  return {1e-10 * diameter, 1e-10 * diameter * diameter};
}

/// The light's outline in its plane: every vertex of a visible region lies
/// on or inside it. An aspect taken past one of its events can keep a valid
/// loop shape with vertices beyond a light edge (an occluder edge's image
/// that left the light, still bounding a loop): its value then counts area
/// outside the light (session 26: a strip edit on clutter-1000 gave 5 % too
/// much). The slack, 1e-9 of the light's diameter, covers the rounding of
/// vertices built on a light edge; a region reaching past it by less changes
/// the value by less than that relative. Checked where an aspect is taken to
/// another face's point (moveAspect: carried or edited), not at the corners
/// of its own face, where x may lie on a generator's line (a contact's
/// corner) and the fallbacks there are another matter.
class LightOutline {
 public:
  LightOutline(const Light& light, const Vec3& axis) : corners_(light.polygon) {
    const std::size_t n = corners_.size();
    Vec3 centroid{0, 0, 0};
    for (const Vec3& c : corners_) centroid = centroid + c * (1.0 / static_cast<double>(n));
    double diameter = 0.0;
    for (const Vec3& a : corners_)
      for (const Vec3& b : corners_) diameter = std::max(diameter, norm(b - a));
    slack_ = 1e-9 * diameter;
    for (std::size_t k = 0; k < n; ++k) {
      Vec3 inward = cross(axis, corners_[(k + 1) % n] - corners_[k]);
      const double size = norm(inward);
      inward = size > 0 ? inward / size : inward;
      if (dot(inward, centroid - corners_[k]) < 0) inward = inward * -1.0;
      inward_.push_back(inward);
    }
  }
  bool holds(const Vec3& v) const {
    for (std::size_t k = 0; k < corners_.size(); ++k)
      if (dot(inward_[k], v - corners_[k]) < -slack_) return false;
    return true;
  }

 private:
  const std::vector<Vec3>& corners_;
  std::vector<Vec3> inward_;
  double slack_ = 0.0;
};

}  // namespace

std::optional<double> evaluateAspectChecked(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                            const Vec3& normal, AspectPoint where) {
  const PolygonPlane lightPlane = polygonPlane(light.polygon);
  const Vec3 axis = lightPlane.normal;
  if (!(signedPlaneDistance(x, lightPlane) > 0)) return 0.0;  // behind the emitter
  Conditioning conditioning;
  const auto loops = rebuild(aspect, light, x, normal, conditioning);
  for (const auto& loop : loops) noteLambertEdges(loop, x, conditioning);
  // A vertex hinging on nearly parallel planes (nearly parallel occluder
  // edges seen from x, x nearly on an edge's line) is built from doubles
  // far less accurately than the value must be: off by ε / sine, which
  // reaches 1e-9 of the scene's size below this.
  if (conditioning.worst < kWorstSine) return std::nullopt;
  const FoldSlack slack = foldSlack(where, light);
  double factor = 0.0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    for (const Vec3& v : loop)
      if (!isFinite(v)) return std::nullopt;
    // Same turning sense as the loop had where the aspect was taken.
    const double now = signedArea(loop, axis), then = signedArea(aspect.loops[l].vertices, axis);
    // (A loop shrinking to nothing at the face's edge keeps area zero: fine.)
    if (now * then < 0 && std::fabs(now) > std::max(1e-12 * std::fabs(then), slack.area)) return std::nullopt;
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        if (properlyCross(loop[i], loop[(i + 1) % n], loop[j], loop[(j + 1) % n], axis, slack.length))
          return std::nullopt;
      }
    factor += lambertLoopFactor(x, normal, loop);
  }
  // The visible part is a part of the light: more than the unoccluded value
  // means the aspect does not hold at x.
  const double value = light.radiance * std::fabs(factor);
  const double unoccluded = light.radiance * unoccludedPolygonFactor(x, normal, light.polygon);
  if (value > unoccluded * (1 + 1e-9) + 1e-300) return std::nullopt;
  return value;
}

std::optional<VisibleRegion> moveAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                        const Vec3& normal) {
  if (!(signedPlaneDistance(x, polygonPlane(light.polygon)) > 0)) return std::nullopt;
  const std::optional<double> value = evaluateAspectChecked(aspect, light, x, normal);
  if (!value) return std::nullopt;
  VisibleRegion moved = aspect;
  const auto loops = rebuildAspect(aspect, light, x, normal);
  const LightOutline outline(light, polygonPlane(light.polygon).normal);
  for (const auto& loop : loops)
    for (const Vec3& v : loop)
      if (!outline.holds(v)) return std::nullopt;
  for (std::size_t l = 0; l < loops.size(); ++l) moved.loops[l].vertices = loops[l];
  moved.irradiance = *value;
  return moved;
}

}  // namespace penumbra
