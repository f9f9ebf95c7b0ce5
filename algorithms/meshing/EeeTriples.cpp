// EEE surfaces of three occluder edges (type 5): candidates from the lines
// that end their families (EEV lines of non-emitter pairs, exactly; EEEE
// lines of type 4 families, by dense sampling), cast along one of the edges.

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <functional>

#include "events/Tangency.h"
#include "meshing/DiscontinuityMesherImpl.h"
#include "meshing/MotionVolumeBuilder.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

ExactFT valueAt(const ExactPlane3& plane, const ExactPoint3& p) {
  return plane.a() * p.x() + plane.b() * p.y() + plane.c() * p.z() + plane.d();
}

/// collectEevTriples' tests in doubles, for an edge F = pq crossing the
/// plane of W and E: true only where the crossing x of the exact test would
/// clearly fail one of them (behind the light, outside the double wedge of W
/// over E, or the line W–x missing the light's chord), each by a margin of
/// 1e-6 of the scene's size, a thousand times what x can be off (edges
/// crossing the plane at a grazing angle, where x is ill-conditioned, are
/// left to the exact tests).
class ClearlyNoEevTriple {
 public:
  ClearlyNoEevTriple(const ExactPlane3& plane, const ExactAffine& lightPlane, const Vec3& w, const Vec3& a, const Vec3& b,
                     const std::vector<ExactPoint3>& chord, double sceneSize)
      : plane_{approx(plane.a()), approx(plane.b()), approx(plane.c()), approx(plane.d())},
        light_{approx(lightPlane.a), approx(lightPlane.b), approx(lightPlane.c), approx(lightPlane.d)},
        w_(w), a_(a), b_(b), normal_(cross(a - w, b - w)), size_(sceneSize) {
    for (const ExactPoint3& c : chord) chord_.push_back(nearDoubles(c));
  }

  bool operator()(const Vec3& p, const Vec3& q) const {
    const double vp = value(plane_, p), vq = value(plane_, q);
    if (!((vp > 0) != (vq > 0)) || vp == 0 || vq == 0) return false;
    // The values' rounding (plane coefficients and products), and the
    // crossing off by at most that over their difference (|vp| + |vq|).
    const double planeNorm = norm(Vec3{plane_[0], plane_[1], plane_[2]});
    const double slack = 1e-12 * (planeNorm * (size_ + std::fmax(maxAbs(p), maxAbs(q))) + std::fabs(plane_[3]));
    const double offBy = norm(q - p) * (4 * slack / std::fabs(vp - vq) + 1e-15);
    if (!(offBy <= 1e-9 * size_)) return false;  // grazing: ill-conditioned
    const Vec3 x = p + (q - p) * (vp / (vp - vq));
    const double margin = 1e-6 * size_;
    // Behind the light's plane.
    const double lightNorm = norm(Vec3{light_[0], light_[1], light_[2]});
    if (value(light_, x) < -margin * lightNorm) return true;
    // Outside the double wedge of W over E: on one side of both lines W–A and W–B.
    const auto sa = distanceFromLine(a_, x), sb = distanceFromLine(b_, x);
    if (sa && sb && ((*sa > margin && *sb > margin) || (*sa < -margin && *sb < -margin))) return true;
    // The line W–x misses the light's chord: all of it on one side. Its
    // direction is off by offBy / |x - W|: only tested with x a hundredth of
    // the scene away (the chord is within the scene: off by 1e-7 of it).
    if (chord_.empty() || !(norm(x - w_) > 1e-2 * size_)) return false;
    bool allLeft = true, allRight = true;
    for (const Vec3& c : chord_) {
      const auto s = distanceFromLine(x, c);
      if (!s) return false;
      allLeft = allLeft && *s > margin;
      allRight = allRight && *s < -margin;
    }
    return allLeft || allRight;
  }

 private:
  static double approx(const ExactFT& v) {
    const std::pair<double, double> i = CGAL::to_interval(v);
    return 0.5 * i.first + 0.5 * i.second;
  }
  static double value(const std::array<double, 4>& f, const Vec3& p) { return f[0] * p.x + f[1] * p.y + f[2] * p.z + f[3]; }
  /// The signed distance of y from the line through W and `through`, in the
  /// plane (the sign of the exact sideOf); nothing where the line's direction
  /// is too short to trust.
  std::optional<double> distanceFromLine(const Vec3& through, const Vec3& y) const {
    const Vec3 t = through - w_;
    const double length = norm(t), nn = norm(normal_);
    if (!(length > 1e-3 * size_) || !(nn > 0)) return std::nullopt;
    return dot(cross(t, y - w_), normal_) / (nn * length);
  }

  std::array<double, 4> plane_, light_;
  Vec3 w_, a_, b_, normal_;
  std::vector<Vec3> chord_;
  double size_;
};

/// The parts of the runs where the family's lines are events: they cross
/// the light and all three edges are outline edges seen along them. E1's
/// and E2's status is fixed on each run (its changes are rational breaks of
/// the runs: tested exactly at a run's middle); the light's edges and the
/// planes of E0's faces are crossed where a polynomial of degree at most 3
/// in t vanishes. Those roots are located in doubles (a scan of 512 lines a
/// run, then bisection to the last bit), so a part can be short without
/// being missed, unless two roots lie within one step. castEee's exact
/// samples and bisection then work inside each part.
std::vector<std::pair<ExactFT, ExactFT>> eventRuns(const EeeFamily& family, const LightFrame& light,
                                                   const std::vector<std::pair<ExactFT, ExactFT>>& runs,
                                                   const std::vector<Vec3>& e0FaceNormals,
                                                   const std::function<bool(const Vec3& eye, int which)>& outline) {
  const Vec3 e0 = toVec3(family.lightFrom), e1 = toVec3(family.lightTo);
  const Vec3 a1 = toVec3(family.a1), b1 = toVec3(family.b1), a2 = toVec3(family.a2), b2 = toVec3(family.b2);
  const ExactAffine& plane = light.chart.plane();
  const Vec3 normal{CGAL::to_double(plane.a), CGAL::to_double(plane.b), CGAL::to_double(plane.c)};
  const double offset = CGAL::to_double(plane.d);
  const std::size_t n = light.vertices.size();
  auto pointAt = [&](double t) { return e0 + (e1 - e0) * t; };
  auto directionAt = [&](double t) {
    const Vec3 p = pointAt(t);
    return cross(cross(a1 - p, b1 - p), cross(a2 - p, b2 - p));
  };
  auto originAt = [&](double t) {
    const Vec3 p = pointAt(t), d = directionAt(t);
    return p - d * ((dot(normal, p) + offset) / dot(normal, d));
  };
  // Sign pattern: the light's plane against the line, the origin against
  // each light edge, the line against each plane of E0's faces.
  auto state = [&](double t) {
    const Vec3 d = directionAt(t);
    std::vector<int> signs;
    auto sign = [](double x) { return (x > 0) - (x < 0); };
    signs.push_back(sign(dot(normal, d)));
    const Vec3 origin = originAt(t);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& u = light.vertices[k];
      const Vec3& v = light.vertices[(k + 1) % n];
      signs.push_back(sign(dot(cross(v - u, origin - u), normal)));
    }
    for (const Vec3& m : e0FaceNormals) signs.push_back(sign(dot(m, d)));
    return signs;
  };
  auto onLight = [&](double t) {
    const Vec3 origin = originAt(t);
    int positive = 0, negative = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& u = light.vertices[k];
      const Vec3& v = light.vertices[(k + 1) % n];
      const double side = dot(cross(v - u, origin - u), normal);
      positive += side > 0;
      negative += side < 0;
    }
    return positive == 0 || negative == 0;
  };
  constexpr int steps = 512;
  std::vector<std::pair<ExactFT, ExactFT>> parts;
  for (const auto& [t0, t1] : runs) {
    const double d0 = CGAL::to_double(t0), d1 = CGAL::to_double(t1);
    const double mid = CGAL::to_double((t0 + t1) / 2);
    // E1 and E2: seen along a line through ℓ(t), their planes hold ℓ(t).
    if (!std::isfinite(mid) || !outline(pointAt(mid), 1) || !outline(pointAt(mid), 2)) continue;
    std::vector<double> breaks{d0, d1};
    double previousT = d0;
    std::vector<int> previous = state(d0);
    for (int i = 1; i <= steps; ++i) {
      const double t = d0 + (d1 - d0) * i / steps;
      std::vector<int> current = state(t);
      if (current != previous) {
        double lo = previousT, hi = t;
        for (int j = 0; j < 60 && hi - lo > 0; ++j) {
          const double m = 0.5 * (lo + hi);
          if (m <= lo || m >= hi) break;
          (state(m) == previous ? lo : hi) = m;
        }
        breaks.push_back(hi);
      }
      previous = std::move(current);
      previousT = t;
    }
    std::sort(breaks.begin(), breaks.end());
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      const double m = 0.5 * (breaks[i] + breaks[i + 1]);
      const Vec3 origin = originAt(m);
      const bool finite = std::isfinite(origin.x) && std::isfinite(origin.y) && std::isfinite(origin.z);
      if (!(breaks[i] < breaks[i + 1]) || !finite) continue;
      if (!onLight(m) || !outline(origin, 0)) continue;
      // A step wider on each side: the exact samples then straddle the true
      // ends, where castEee bisects and runs the curve a hair past them.
      const double step = (d1 - d0) / steps;
      ExactFT from = i == 0 ? t0 : ExactFT(breaks[i] - step);
      ExactFT to = i + 2 == breaks.size() ? t1 : ExactFT(breaks[i + 1] + step);
      if (from < t0) from = t0;
      if (to > t1) to = t1;
      if (!(from < to)) continue;
      if (!parts.empty() && !(parts.back().second < from)) {
        if (parts.back().second < to) parts.back().second = to;
      } else {
        parts.emplace_back(from, to);
      }
    }
  }
  return parts;
}

}  // namespace

EeeTripleKey DiscontinuityMesher::Impl::eeeTripleKey(int light, int e0, int e1, int e2) {
  std::array<int, 3> edges{e0, e1, e2};
  std::sort(edges.begin(), edges.end());
  return {light, edges[0], edges[1], edges[2]};
}

void DiscontinuityMesher::Impl::collectEevTriples(int lightId, int w, int e, const ExactPoint3& a, const ExactPoint3& b,
                                                  const ExactPlane3& plane, const std::vector<ExactPoint3>& chord,
                                                  const std::vector<int>& candidates, bool movedOnly) {
  const LightFrame& light = lights[lightId];
  const TopologyVertex& vertex = topology.vertices()[w];
  const ExactPoint3 pw = toExact(vertex.position);
  const ExactVector3 normal = CGAL::cross_product(a - pw, b - pw);
  // Side of x about the line through W and `through`, in the plane.
  auto sideOf = [&](const ExactPoint3& through, const ExactPoint3& x) {
    return CGAL::sign(CGAL::cross_product(through - pw, x - pw) * normal);
  };
  const PlaneSignFilter planeSign(plane);
  const ClearlyNoEevTriple clearlyNot(plane, light.chart.plane(), vertex.position, nearDoubles(a), nearDoubles(b),
                                      chord, scene.size);
  for (int f : candidates) {
    const TopologyEdge& third = topology.edges()[f];
    if (f == e || third.v0 == w || third.v1 == w || sharesVertex(f, e)) continue;
    if (movedOnly && !scope.wants(third.object)) continue;
    if (third.polygons.empty() || inLightPlane(lightId, third.polygons)) continue;
    // Most edges lie on one side of the plane: intervals tell, no exact value needed.
    const auto sp = planeSign.at(topology.vertices()[third.v0].position);
    const auto sq = planeSign.at(topology.vertices()[third.v1].position);
    if (sp && sq && *sp * *sq != CGAL::NEGATIVE) continue;
    // Of those crossing it, most fail a test below by far: doubles tell.
    if (clearlyNot(topology.vertices()[third.v0].position, topology.vertices()[third.v1].position)) continue;
    const ExactPoint3 p = toExact(topology.vertices()[third.v0].position);
    const ExactPoint3 q = toExact(topology.vertices()[third.v1].position);
    const ExactFT vp = valueAt(plane, p), vq = valueAt(plane, q);
    // F must cross the plane at one point (an F in the plane, or touching it
    // at an end, meets W's lines in EV events already cast).
    if (CGAL::sign(vp) * CGAL::sign(vq) != CGAL::NEGATIVE) continue;
    const ExactPoint3 x = lerp(p, q, vp / (vp - vq));
    if (CGAL::sign(light.chart.plane()(x)) != CGAL::POSITIVE) continue;
    // The line W–x must meet E (x in the double wedge of W over E) ...
    if (sideOf(a, x) * sideOf(b, x) == CGAL::POSITIVE) continue;
    // ... and the light's chord.
    bool left = false, right = false, on = false;
    for (const ExactPoint3& c : chord) {
      const CGAL::Sign s = sideOf(x, c);
      left = left || s == CGAL::POSITIVE;
      right = right || s == CGAL::NEGATIVE;
      on = on || s == CGAL::ZERO;
    }
    if (!on && !(left && right)) continue;
    for (int ew : vertex.edges)
      if (ew != e && ew != f && !sharesVertex(ew, e) && !sharesVertex(ew, f))
        eeeTriples.insert(eeeTripleKey(lightId, ew, e, f));
  }
}

void DiscontinuityMesher::Impl::collectEeeeTriples(const EeeKey& key, const EeeCast& cast, bool movedOnly) {
  const int lightId = key[0];
  const LightFrame& light = lights[lightId];
  const TopologyEdge &edge1 = topology.edges()[key[2]], &edge2 = topology.edges()[key[3]];
  const auto position = [&](int v) { return topology.vertices()[v].position; };
  const Vec3 a1 = position(edge1.v0), b1 = position(edge1.v1), a2 = position(edge2.v0), b2 = position(edge2.v1);
  const auto segment = lightSegment(lightId, key[1]);
  if (!segment) return;
  const Vec3 l0 = toVec3(segment->first), l1 = toVec3(segment->second);
  const Vec3 lightNormal = polygonPlane(light.vertices).normal;
  struct Third {
    int edge;
    Vec3 q, g;
  };
  // Every line of the family lies in a plane through E1's line and a point
  // of the light segment: in the double wedge those planes sweep, where the
  // planes through l0 and l1 (each signed positive at the other end) agree
  // in sign; the same for E2. An edge outside either wedge (by more than a
  // hair, lengthened by ten times meets' slack) crosses no line of it.
  const double hair = 1e-9 * scene.size;
  struct Wedge {
    Vec3 at, n0, n1;
    bool everywhere = false;
  };
  auto wedgeOf = [&](const Vec3& a, const Vec3& b) {
    Wedge w{a, cross(b - a, l0 - a), cross(b - a, l1 - a)};
    const double s0 = dot(w.n0, l1 - a), s1 = dot(w.n1, l0 - a);
    const double l = norm(w.n0), m = norm(w.n1);
    if (!(l > 0 && m > 0) || !(std::fabs(s0) > hair * l) || !(std::fabs(s1) > hair * m)) {
      w.everywhere = true;  // the light segment nearly in a plane through the edge
      return w;
    }
    w.n0 = w.n0 * ((s0 > 0 ? 1.0 : -1.0) / l);
    w.n1 = w.n1 * ((s1 > 0 ? 1.0 : -1.0) / m);
    return w;
  };
  auto mayMeetWedge = [&](const Wedge& w, const Vec3& p, const Vec3& q) {
    if (w.everywhere) return true;
    const double f0p = dot(w.n0, p - w.at), f0q = dot(w.n0, q - w.at);
    const double f1p = dot(w.n1, p - w.at), f1q = dot(w.n1, q - w.at);
    auto clear = [&](double x, double y) { return (x > hair && y > hair) || (x < -hair && y < -hair); };
    // Outside only where f0 and f1 keep opposite signs all along.
    return !(clear(f0p, f0q) && clear(f1p, f1q) && (f0p > 0) != (f1p > 0));
  };
  const Wedge wedge1 = wedgeOf(a1, b1), wedge2 = wedgeOf(a2, b2);
  std::vector<Third> thirds;
  for (int f : edgesNear(cast.voxels)) {
    const TopologyEdge& third = topology.edges()[f];
    if (f == key[2] || f == key[3] || sharesVertex(f, key[2]) || sharesVertex(f, key[3])) continue;
    if (movedOnly && !scope.wants(third.object)) continue;
    if (third.polygons.empty() || inLightPlane(lightId, third.polygons)) continue;
    {
      const Vec3 p = position(third.v0), q = position(third.v1), g = q - p;
      const Vec3 from = p - g * 1e-5, to = q + g * 1e-5;
      if (!mayMeetWedge(wedge1, from, to) || !mayMeetWedge(wedge2, from, to)) continue;
    }
    thirds.push_back({f, position(third.v0), position(third.v1) - position(third.v0)});
  }
  if (thirds.empty()) return;
  struct LineAt {
    Vec3 p, d;
    bool valid = false;
  };
  auto lineAt = [&](double t) {
    LineAt line;
    line.p = l0 + (l1 - l0) * t;
    line.d = cross(cross(a1 - line.p, b1 - line.p), cross(a2 - line.p, b2 - line.p));
    if (dot(line.d, lightNormal) < 0) line.d = line.d * -1.0;
    line.valid = norm(line.d) > 0;
    return line;
  };
  auto side = [](const LineAt& line, const Third& f) {
    const Vec3 w = f.q - line.p, m = cross(line.d, f.g);
    const double scale = norm(w) * norm(line.d) * norm(f.g);
    return scale > 0 ? dot(w, m) / scale : 0.0;
  };
  // Does the line meet F's segment beyond the light?
  auto meets = [](const LineAt& line, const Third& f) {
    const Vec3 w = line.p - f.q;
    const double dd = dot(line.d, line.d), dg = dot(line.d, f.g), gg = dot(f.g, f.g);
    const double denominator = dd * gg - dg * dg;
    if (!(denominator > 0)) return false;
    const double s = (dg * dot(f.g, w) - gg * dot(line.d, w)) / denominator;
    const double v = (dd * dot(f.g, w) - dg * dot(line.d, w)) / denominator;
    return s > 0 && v > -1e-6 && v < 1 + 1e-6;
  };
  constexpr int steps = 64;
  constexpr double margin = 1e-9;
  for (const auto& [t0, t1] : cast.intervals) {
    const double d0 = CGAL::to_double(t0), d1 = CGAL::to_double(t1);
    LineAt previous = lineAt(d0);
    for (int i = 1; i <= steps; ++i) {
      const double t = d0 + (d1 - d0) * i / steps;
      const LineAt line = lineAt(t);
      if (previous.valid && line.valid)
        for (const Third& f : thirds) {
          const double s0 = side(previous, f), s1 = side(line, f);
          if (!(s0 * s1 <= 0 || std::fabs(s0) <= margin || std::fabs(s1) <= margin)) continue;
          const double u = s0 == s1 ? 0.5 : s0 / (s0 - s1);
          const LineAt crossing = lineAt(d0 + (d1 - d0) * (i - 1 + std::clamp(u, 0.0, 1.0)) / steps);
          if (crossing.valid && (meets(crossing, f) || meets(previous, f) || meets(line, f)))
            eeeTriples.insert(eeeTripleKey(lightId, key[2], key[3], f.edge));
        }
      previous = line;
    }
  }
}

void DiscontinuityMesher::Impl::collectEevTriplesOfStaticPairs(int lightId, const std::vector<Box3>& movedBoxes) {
  std::vector<EevPair>& pairs = eevPairs[lightId];
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                             [&](const EevPair& pair) {
                               return scope.wants(objectOfVertex(pair.vertex)) || scope.wants(objectOfEdge(pair.edge));
                             }),
              pairs.end());
  // The moved objects' edges are few: each is tried against every pair
  // whose region its object may reach (a union of voxel lists per pair cost
  // most of an update's own casting in a cluttered scene).
  std::vector<std::pair<int, Box3>> movedEdges;
  for (int f = 0; f < topology.edgeCount(); ++f) {
    const TopologyEdge& edge = topology.edges()[f];
    if (!scope.wants(edge.object)) continue;
    Box3 box;
    box.add(topology.vertices()[edge.v0].position);
    box.add(topology.vertices()[edge.v1].position);
    movedEdges.emplace_back(f, box);
  }
  std::vector<int> candidates;
  for (const EevPair& pair : pairs) {
    bool near = false;
    for (const Box3& box : movedBoxes) near = near || pair.region.overlaps(box);
    if (!near) continue;
    // The region holds every point of the pair's lines: an edge crossing one
    // has its box meet it.
    candidates.clear();
    for (const auto& [f, box] : movedEdges)
      if (box.overlaps(pair.region)) candidates.push_back(f);
    if (candidates.empty()) continue;
    const ExactPoint3 pw = toExact(topology.vertices()[pair.vertex].position);
    collectEevTriples(lightId, pair.vertex, pair.edge, pair.a, pair.b, ExactPlane3(pw, pair.a, pair.b), pair.chord,
                      candidates, true);
  }
}

std::optional<DiscontinuityMesher::Impl::EeeCast> DiscontinuityMesher::Impl::castEeeTripleFamily(
    const EeeTripleKey& key) {
  const int lightId = key[0];
  const LightFrame& light = lights[lightId];
  auto at = [&](int v) { return toExact(topology.vertices()[v].position); };
  // The edge the lines are parametrised along (E0), then E1 and E2. From a
  // point off the plane of two parallel edges no line meets both, so their
  // family (the pencil in that plane through where the third edge pierces
  // it) is parametrised along one of them.
  const std::array<int, 3> order = parallelPencilEdges(key[2], key[3]) ? std::array<int, 3>{key[2], key[1], key[3]}
                                                                  : std::array<int, 3>{key[1], key[2], key[3]};
  const TopologyEdge &edge0 = topology.edges()[order[0]], &edge1 = topology.edges()[order[1]],
                     &edge2 = topology.edges()[order[2]];
  EeeFamily family{at(edge0.v0), at(edge0.v1), at(edge1.v0), at(edge1.v1), at(edge2.v0), at(edge2.v1),
                   light.exactVertices};
  // Along E0 the lines pass an end of E1 or E2, or turn E1 or E2 from an
  // outline edge into none, where E0 crosses a plane through the other two.
  std::vector<ExactFT> ts{ExactFT(0), ExactFT(1)};
  auto crossing = [&](const ExactPlane3& plane) {
    if (plane.is_degenerate()) return;
    const ExactFT f0 = valueAt(plane, family.lightFrom), f1 = valueAt(plane, family.lightTo);
    if (CGAL::sign(f0) * CGAL::sign(f1) == CGAL::NEGATIVE) ts.push_back(f0 / (f0 - f1));
  };
  for (const ExactPoint3& v : {family.a1, family.b1}) crossing(ExactPlane3(v, family.a2, family.b2));
  for (const ExactPoint3& v : {family.a2, family.b2}) crossing(ExactPlane3(v, family.a1, family.b1));
  for (int e : {order[1], order[2]})
    for (int polygonId : topology.edges()[e].polygons) {
      const auto& q = frame.polygons[polygonId].vertices;
      for (std::size_t i = 0; i < q.size(); ++i) {
        const ExactPlane3 plane(toExact(q[i]), toExact(q[(i + 1) % q.size()]), toExact(q[(i + 2) % q.size()]));
        if (!plane.is_degenerate()) {
          crossing(plane);
          break;
        }
      }
    }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  // Keep the runs where the lines meet both segments; whether they cross
  // the light and see all three edges as outline edges changes at
  // irrational t and is decided per sampled line.
  std::vector<std::pair<ExactFT, ExactFT>> intervals;
  auto inUnit = [](const ExactFT& u) { return CGAL::sign(u) != CGAL::NEGATIVE && u <= 1; };
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const auto line = eeeLineAt(family, light.chart.plane(), (ts[i] + ts[i + 1]) / 2);
    if (!line || !inUnit(line->u1) || !inUnit(line->u2)) continue;
    intervals.emplace_back(ts[i], ts[i + 1]);  // not merged: eventRuns tests E1 and E2 once a run
  }
  std::vector<Vec3> e0FaceNormals;
  for (int polygonId : edge0.polygons) e0FaceNormals.push_back(polygonPlane(frame.polygons[polygonId].vertices).normal);
  intervals = eventRuns(family, light, intervals, e0FaceNormals, [&](const Vec3& eye, int which) {
    return planeTangentAtEdge(topology, frame, order[which], eye);
  });
  if (intervals.empty()) return std::nullopt;
  std::vector<Vec3> ends{toVec3(family.lightFrom), toVec3(family.lightTo), toVec3(family.a1),
                         toVec3(family.b1),        toVec3(family.a2),      toVec3(family.b2)};
  Box3 region = linesBeyondBox(light.vertices, ends, reach, !allInFront(lightId, ends));
  for (const Vec3& v : light.vertices) region.add(v);
  EeeCast result;
  result.voxels = grid.voxelsOfBox(region);
  auto adjacentConvex = [&](int polygonId) {
    if (!polygonConvex[polygonId]) return false;
    for (int e : {key[1], key[2], key[3]})
      for (int face : topology.edges()[e].polygons)
        if (face == polygonId) return true;
    return false;
  };
  std::vector<const ExactTriangle*> blockers;
  for (int polygonId : grid.polygonsNear(result.voxels)) {
    if (light.polygonInPlane[polygonId] || adjacentConvex(polygonId)) continue;
    for (const ExactTriangle& t : triangles[polygonId]) blockers.push_back(&t);
  }
  const EeeLineFilter allOutline = [&](const EeeLine& line) {
    for (int e : {key[1], key[2], key[3]})
      if (!planeTangentAtEdge(topology, frame, e, line.origin)) return false;
    return true;
  };
  ++stats.surfacesCast;
  result.pieces = castEee(family, light.chart.plane(), intervals, blockers, eeeCastOptions(lightId), &result.lineEnds,
                          allOutline, {}, nullptr, hidingExemption());
  result.planar = eeeFamilyIsPlanar(family);
  return result;
}

void DiscontinuityMesher::Impl::castEeeTripleSurfaces(int lightId) {
  const double total = std::max<std::size_t>(1, eeeTriples.size());
  std::size_t done = 0;
  for (auto it = eeeTriples.begin(); it != eeeTriples.end();) {
    if (++done % 64 == 0) castingProgress(lightId, 5.5 + 0.5 * static_cast<double>(done) / total);
    const EeeTripleKey key = *it;
    if (key[0] != lightId) {
      ++it;
      continue;
    }
    it = eeeTriples.erase(it);
    auto cast = castEeeTripleFamily(key);
    if (!cast) continue;
    DiscontinuitySurface surface;
    surface.type = EventType::EeeOccluders;
    surface.lightId = lightId;
    surface.generators.edges = {key[1], key[2], key[3]};
    surface.pieces = std::move(cast->pieces);
    surface.straightTrace = cast->planar;
    PencilFrontier frontier;
    frontier.everywhere = cast->lineEnds.unbounded;
    frontier.darkEnds = std::move(cast->lineEnds.darkEnds);
    registerSurface(std::move(surface), cast->voxels, std::nullopt, std::move(frontier));
  }
}

}  // namespace penumbra
