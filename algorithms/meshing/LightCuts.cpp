// Events of the light's cuts by polygons crossing it (DiscontinuityMesherImpl.h,
// LightCut). A wall that reaches into a panel hides, from a point in front of
// it, the panel's part behind its plane: the cut is an edge of what that
// point sees, however thin the part behind (the geometry fuzzer's
// wall-in-light-edge-plane-nudged: 1.24e-8 m).

#include <algorithm>

#include "meshing/DiscontinuityMesherImpl.h"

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

}  // namespace

std::vector<LightCut> DiscontinuityMesher::Impl::lightCuts(int lightId) const {
  const LightFrame& light = lights[lightId];
  const ExactAffine& g = light.chart.plane();
  std::vector<ExactPoint2> lightChart;
  for (const ExactPoint3& v : light.exactVertices) lightChart.push_back(light.chart.toChart(v));
  const std::size_t n = light.exactVertices.size();
  std::vector<LightCut> cuts;
  for (const ScenePolygon& polygon : frame.polygons) {
    if (light.polygonInPlane[polygon.id]) continue;
    const std::size_t first = cuts.size();
    for (const ExactTriangle& triangle : triangles[polygon.id]) {
      const auto crossing = cutTriangle(triangle, g);
      if (!crossing) continue;
      const auto& [p, q] = *crossing;
      const auto inside = insideConvex(light.chart.toChart(p), light.chart.toChart(q), lightChart);
      if (!inside) continue;
      LightCut cut{polygon.id, lerp(p, q, inside->first), lerp(p, q, inside->second)};
      // Along a light edge the cut is that edge (or part of it): nothing new.
      bool onEdge = false;
      for (std::size_t k = 0; k < n && !onEdge; ++k)
        onEdge = CGAL::collinear(light.exactVertices[k], light.exactVertices[(k + 1) % n], cut.a) &&
                 CGAL::collinear(light.exactVertices[k], light.exactVertices[(k + 1) % n], cut.b);
      if (onEdge) continue;
      // Triangles of one plane polygon cut it in one straight run: joined.
      bool joined = false;
      for (std::size_t c = first; c < cuts.size() && !joined; ++c) {
        LightCut& run = cuts[c];
        if (!CGAL::collinear(run.a, run.b, cut.a) || !CGAL::collinear(run.a, run.b, cut.b)) continue;
        if (run.b == cut.a) run.b = cut.b, joined = true;
        else if (run.a == cut.b) run.a = cut.a, joined = true;
        else if (run.a == cut.a) run.a = cut.b, joined = true;
        else if (run.b == cut.b) run.b = cut.a, joined = true;
      }
      if (!joined) cuts.push_back(cut);
    }
    for (std::size_t c = first; c < cuts.size(); ++c)
      for (const ExactPoint3& v : light.exactVertices) {
        cuts[c].aIsLightVertex = cuts[c].aIsLightVertex || cuts[c].a == v;
        cuts[c].bIsLightVertex = cuts[c].bIsLightVertex || cuts[c].b == v;
      }
  }
  return cuts;
}

void DiscontinuityMesher::Impl::castLightCutSurfaces(int lightId) {
  if (!castsFor(lightId)) return;
  for (const LightCut& cut : lightCuts(lightId)) {
    if (!analysis.casts(lightId, cut.polygonId)) {
      ++stats.skips.featuresOfSilentPolygons;
      continue;
    }
    DiscontinuitySurface prototype;
    prototype.lightId = lightId;
    prototype.generators.cutPolygon = cut.polygonId;
    prototype.type = EventType::EvLightVertex;
    for (int end = 0; end < 2; ++end) {
      if (end == 0 ? cut.aIsLightVertex : cut.bIsLightVertex) continue;
      prototype.generators.lightVertex = end;
      castApexEvents(prototype, end == 0 ? cut.a : cut.b);
    }
    prototype.type = EventType::EvLightEdge;
    prototype.generators.lightVertex = -1;
    castSegmentEvents(prototype, cut.a, cut.b);
  }
}

}  // namespace penumbra
