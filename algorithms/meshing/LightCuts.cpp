// Events of the light's cuts by polygons crossing it (DiscontinuityMesherImpl.h,
// LightCut). A wall that reaches into a panel hides, from a point in front of
// it, the panel's part behind its plane: the cut is an edge of what that
// point sees, however thin the part behind (the geometry fuzzer's
// wall-in-light-edge-plane-nudged: 1.24e-8 m).

#include <algorithm>

#include "meshing/DiscontinuityMesherImpl.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

/// The parameter range [t0, t1] ⊂ [0, 1] of segment a–b (points of the light's
/// plane, in its chart) inside the convex light polygon `light` (chart), if
/// any of positive length.
std::optional<std::pair<ExactFT, ExactFT>> insideConvex(const ExactPoint2& a, const ExactPoint2& b,
                                                        const std::vector<ExactPoint2>& light) {
  const std::size_t n = light.size();
  ExactFT area(0);
  for (std::size_t k = 0; k < n; ++k) {
    const ExactPoint2& p = light[k];
    const ExactPoint2& q = light[(k + 1) % n];
    area += p.x() * q.y() - q.x() * p.y();
  }
  const CGAL::Sign inward = CGAL::sign(area);
  if (inward == CGAL::ZERO) return std::nullopt;
  ExactFT t0(0), t1(1);
  for (std::size_t k = 0; k < n; ++k) {
    const ExactPoint2& p = light[k];
    const ExactPoint2& q = light[(k + 1) % n];
    // s(t) = cross(q − p, x(t) − p): linear in t, of sign `inward` inside.
    auto side = [&](const ExactPoint2& x) { return (q.x() - p.x()) * (x.y() - p.y()) - (q.y() - p.y()) * (x.x() - p.x()); };
    ExactFT sa = side(a), sb = side(b);
    if (inward == CGAL::NEGATIVE) {
      sa = -sa;
      sb = -sb;
    }
    if (CGAL::sign(sa) == CGAL::NEGATIVE && CGAL::sign(sb) == CGAL::NEGATIVE) return std::nullopt;
    if (CGAL::sign(sa) != CGAL::NEGATIVE && CGAL::sign(sb) != CGAL::NEGATIVE) continue;
    const ExactFT t = sa / (sa - sb);
    if (CGAL::sign(sa) == CGAL::NEGATIVE) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (t0 >= t1) return std::nullopt;
  return std::make_pair(t0, t1);
}

/// A point on the light's plane, in the contract's sense (within 1e-9 of the
/// scene's size, the rule for polygons lying in it), and not behind it.
struct PlaneContact {
  const ExactAffine& g;
  PolygonPlane plane;
  double tolerance;
  bool on(const Vec3& v) const {
    return std::fabs(signedPlaneDistance(v, plane)) <= tolerance && CGAL::sign(g(toExact(v))) != CGAL::NEGATIVE;
  }
  bool inFront(const Vec3& v) const {
    return signedPlaneDistance(v, plane) > tolerance && CGAL::sign(g(toExact(v))) == CGAL::POSITIVE;
  }
  /// v moved along the normal onto the plane (exact; v itself when on it).
  ExactPoint3 onto(const Vec3& v) const {
    const ExactPoint3 p = toExact(v);
    const ExactFT t = g(p) / (g.a * g.a + g.b * g.b + g.c * g.c);
    return ExactPoint3(p.x() - t * g.a, p.y() - t * g.b, p.z() - t * g.c);
  }
};

/// An edge of the polygon's outline lying on the light's plane with the
/// triangle in front of it: seen from any point in front, the polygon's
/// image on the light's plane has that edge as one of its own (a box whose
/// top face lies in the light's plane hides the light's part under that face
/// behind its sides' top edges, the geometry fuzzer's
/// box-top-up-to-light-plane). An edge a hair in front (1e-13 m) is taken
/// onto the plane: its events then lie that hair from the true ones, while
/// the true ones, whose lines meet the light within that hair of the edge,
/// are families no sampling of the light edge resolves.
std::optional<std::pair<ExactPoint3, ExactPoint3>> touchingEdge(const ExactTriangle& triangle,
                                                                const std::array<Vec3, 3>& corners,
                                                                const PlaneContact& contact) {
  for (int i = 0; i < 3; ++i) {
    if (triangle.across[i]) continue;  // a diagonal: the polygon crosses the plane there (cutTriangle)
    const Vec3& p = corners[i];
    const Vec3& q = corners[(i + 1) % 3];
    if (contact.on(p) && contact.on(q) && contact.inFront(corners[(i + 2) % 3]))
      return std::make_pair(contact.onto(p), contact.onto(q));
  }
  return std::nullopt;
}

}  // namespace

std::vector<LightCut> DiscontinuityMesher::Impl::lightCuts(int lightId) const {
  const LightFrame& light = lights[lightId];
  const ExactAffine& g = light.chart.plane();
  std::vector<ExactPoint2> lightChart;
  for (const ExactPoint3& v : light.exactVertices) lightChart.push_back(light.chart.toChart(v));
  const std::size_t n = light.exactVertices.size();
  // A polygon that reaches into the light meets the light's box (a filter).
  Box3 lightBox;
  for (const Vec3& v : light.vertices) lightBox.add(v);
  const double margin = 1e-9 * scene.size;
  lightBox.lo = lightBox.lo - Vec3{margin, margin, margin};
  lightBox.hi = lightBox.hi + Vec3{margin, margin, margin};
  const PlaneContact contact{g, polygonPlane(scene.lights[lightId].polygon), 1e-9 * scene.size};
  std::vector<LightCut> cuts;
  for (const ScenePolygon& polygon : frame.polygons) {
    if (light.polygonInPlane[polygon.id] || !polygon.bounds.overlaps(lightBox)) continue;
    const std::size_t first = cuts.size();
    for (const ExactTriangle& triangle : triangles[polygon.id]) {
      auto crossing = cutTriangle(triangle, g);
      if (!crossing) crossing = touchingEdge(triangle, {triangle.da, triangle.db, triangle.dc}, contact);
      if (!crossing) continue;
      const auto& [p, q] = *crossing;
      const auto inside = insideConvex(light.chart.toChart(p), light.chart.toChart(q), lightChart);
      if (!inside) continue;
      LightCut cut{polygon.id, 0, lerp(p, q, inside->first), lerp(p, q, inside->second)};
      // Along a light edge the cut is that edge (or part of it): nothing new.
      bool onEdge = false;
      for (std::size_t k = 0; k < n && !onEdge; ++k)
        onEdge = CGAL::collinear(light.exactVertices[k], light.exactVertices[(k + 1) % n], cut.a) &&
                 CGAL::collinear(light.exactVertices[k], light.exactVertices[(k + 1) % n], cut.b);
      if (onEdge) continue;
      // Triangles of one plane polygon cut it in one straight run: joined.
      cut.run = static_cast<int>(cuts.size() - first);
      bool joined = false;
      for (std::size_t c = first; c < cuts.size() && !joined; ++c) {
        LightCut& run = cuts[c];
        if (!CGAL::collinear(run.a, run.b, cut.a) || !CGAL::collinear(run.a, run.b, cut.b)) continue;
        if (run.b == cut.a) run.b = cut.b, joined = true;
        else if (run.a == cut.b) run.a = cut.a, joined = true;
        else if (run.a == cut.a) run.a = cut.b, joined = true;
        else if (run.b == cut.b) run.b = cut.a, joined = true;
      }
      if (!joined && cut.run < kMaxCutRuns) cuts.push_back(cut);  // more runs: a polygon of 18+ corners, left out
    }
    // A corner in the light's plane whose two outline neighbours lie in
    // front (a pyramid's apex touching the light): a corner of the
    // polygon's image seen from every point in front, so a light vertex of
    // what such a point sees (a point cut; once per object and point).
    const int m = static_cast<int>(polygon.vertices.size());
    for (int i = 0; i < m; ++i) {
      if (!contact.on(polygon.vertices[i]) || !contact.inFront(polygon.vertices[(i + m - 1) % m]) ||
          !contact.inFront(polygon.vertices[(i + 1) % m]))
        continue;
      const ExactPoint3 v = contact.onto(polygon.vertices[i]);
      if (!insideConvex(light.chart.toChart(v), light.chart.toChart(v), lightChart)) continue;
      const bool known = std::any_of(cuts.begin(), cuts.end(), [&](const LightCut& c) {
        return c.isPoint() && c.a == v && frame.polygons[c.polygonId].objectIndex == polygon.objectIndex;
      });
      const int run = static_cast<int>(cuts.size() - first);
      if (!known && run < kMaxCutRuns) cuts.push_back(LightCut{polygon.id, run, v, v});
    }
    for (std::size_t c = first; c < cuts.size(); ++c)
      for (const ExactPoint3& v : light.exactVertices) {
        cuts[c].aIsLightVertex = cuts[c].aIsLightVertex || cuts[c].a == v;
        cuts[c].bIsLightVertex = cuts[c].bIsLightVertex || cuts[c].b == v;
      }
  }
  return cuts;
}

void DiscontinuityMesher::Impl::refreshLightCuts() {
  for (int l = 0; l < static_cast<int>(lights.size()); ++l) lights[l].cuts = lightCuts(l);
}

std::optional<std::pair<ExactPoint3, ExactPoint3>> DiscontinuityMesher::Impl::lightSegment(int lightId,
                                                                                           int segment) const {
  const LightFrame& light = lights[lightId];
  const int n = static_cast<int>(light.exactVertices.size());
  if (!isCutSegment(segment)) return std::make_pair(light.exactVertices[segment], light.exactVertices[(segment + 1) % n]);
  for (const LightCut& cut : light.cuts)
    if (cut.polygonId == cutPolygonOf(segment) && cut.run == cutRunOf(segment)) return std::make_pair(cut.a, cut.b);
  return std::nullopt;
}

EeeKey DiscontinuityMesher::Impl::eeeKeyOf(const DiscontinuitySurface& surface) {
  const SurfaceGenerators& g = surface.generators;
  const int segment = g.cutPolygon >= 0 ? cutSegment(g.cutPolygon, g.lightEdge) : g.lightEdge;
  return eeeKey(surface.lightId, segment, g.edges[0], g.edges[1]);
}

SurfaceGenerators DiscontinuityMesher::Impl::eeeGenerators(const EeeKey& key) {
  SurfaceGenerators g;
  if (isCutSegment(key[1])) {
    g.cutPolygon = cutPolygonOf(key[1]);
    g.lightEdge = cutRunOf(key[1]);
  } else {
    g.lightEdge = key[1];
  }
  g.edges = {key[2], key[3]};
  return g;
}

void DiscontinuityMesher::Impl::castLightCutSurfaces(int lightId) {
  if (!castsFor(lightId)) return;
  for (const LightCut& cut : lights[lightId].cuts) {
    if (!analysis.casts(lightId, cut.polygonId)) {
      ++stats.skips.featuresOfSilentPolygons;
      continue;
    }
    DiscontinuitySurface prototype;
    prototype.lightId = lightId;
    prototype.generators.cutPolygon = cut.polygonId;
    prototype.generators.lightEdge = cut.run;
    prototype.type = EventType::EvLightVertex;
    for (int end = 0; end < (cut.isPoint() ? 1 : 2); ++end) {
      if (end == 0 ? cut.aIsLightVertex : cut.bIsLightVertex) continue;
      prototype.generators.lightVertex = end;
      castApexEvents(prototype, end == 0 ? cut.a : cut.b);
    }
    if (cut.isPoint()) continue;
    prototype.type = EventType::EvLightEdge;
    prototype.generators.lightVertex = -1;
    castSegmentEvents(prototype, cut.a, cut.b);
  }
}

void DiscontinuityMesher::Impl::collectCutEeeCandidates(int lightId, std::set<EeeKey>& eee) {
  const LightFrame& light = lights[lightId];
  if (!castsFor(lightId) || options.boundariesOnly || light.cuts.empty()) return;
  // EEV lines (W, E) crossing a cut bound the families of the cut with an
  // edge at W and E, as castNonEmitter finds them for the light's edges.
  for (const LightCut& cut : light.cuts) {
    const int segment = cutSegment(cut.polygonId, cut.run);
    const bool cutMoved = scope.wants(frame.polygons[cut.polygonId].objectIndex);
    for (const EevPair& pair : eevPairs[lightId]) {
      if (!cutMoved && !scope.wantsAny({objectOfVertex(pair.vertex), objectOfEdge(pair.edge)})) continue;
      const ExactPoint3 pw = toExact(topology.vertices()[pair.vertex].position);
      const ExactAffine plane = affineOf(ExactPlane3(pw, pair.a, pair.b));
      const ExactFT s0 = plane(cut.a), s1 = plane(cut.b);
      if (CGAL::sign(s0) * CGAL::sign(s1) != CGAL::NEGATIVE) continue;
      const ExactPoint3 x = lerp(cut.a, cut.b, s0 / (s0 - s1));
      const ExactVector3 normal = CGAL::cross_product(pair.a - pw, pair.b - pw);
      auto sideOf = [&](const ExactPoint3& from) { return CGAL::sign(CGAL::cross_product(from - pw, x - pw) * normal); };
      if (sideOf(pair.a) * sideOf(pair.b) == CGAL::POSITIVE) continue;  // outside the wedge of lines through W and E
      for (int e1 : topology.vertices()[pair.vertex].edges) eee.insert(eeeKey(lightId, segment, e1, pair.edge));
    }
  }
  // VEE lines: images of two edges crossing, seen from an end of a cut.
  const std::vector<bool> mayBeOutline = mayBeOutlineEdges(lightId);
  for (const LightCut& cut : light.cuts) {
    if (cut.isPoint()) continue;  // lines through a point and two edges are isolated (VEE): no family
    const int object = frame.polygons[cut.polygonId].objectIndex;
    const int segment = cutSegment(cut.polygonId, cut.run);
    for (const ExactPoint3& end : {cut.a, cut.b}) collectVeeFrom(lightId, toVec3(end), {segment}, object, mayBeOutline, eee);
  }
}

}  // namespace penumbra
