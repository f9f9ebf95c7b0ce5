#include "meshing/DiscontinuityMesher.h"

#include <algorithm>
#include <functional>
#include <cmath>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/convex_hull_2.h>

#include "events/EeeCasting.h"
#include "events/Tangency.h"
#include "geometry/LightCone.h"
#include "geometry/PolygonTriangulation.h"
#include "grid/SortedUnique.h"
#include "mesh/SegmentClipping.h"
#include "meshing/DiscontinuityMesherImpl.h"
#include "scene/PolygonPlane.h"
#include "scene/SceneError.h"

namespace penumbra {

namespace {

/// Whether the plane cuts the light: light vertices strictly on both sides.
bool planeCutsLight(const ExactPlane3& plane, const std::vector<ExactPoint3>& lightVertices) {
  bool above = false, below = false;
  for (const ExactPoint3& v : lightVertices) {
    const CGAL::Oriented_side side = plane.oriented_side(v);
    above = above || side == CGAL::ON_POSITIVE_SIDE;
    below = below || side == CGAL::ON_NEGATIVE_SIDE;
  }
  return above && below;
}

/// The box of every polygon over all of the scene's frames (and of `frame`,
/// which may be a frame built by hand) and of the lights: the grid covers
/// every pose, so an update never leaves it and a full build of any frame
/// uses the same cells.
Box3 sceneBounds(const Scene& scene, const FrameGeometry& frame) {
  Box3 box;
  for (const ScenePolygon& polygon : frame.polygons) box.add(polygon.bounds);
  for (int k = 1; k < scene.frameCount(); ++k)
    for (const ScenePolygon& polygon : scene.frame(k).polygons)
      if (scene.objects[polygon.objectIndex].dynamic) box.add(polygon.bounds);
  if (scene.frameCount() > 1)
    for (const ScenePolygon& polygon : scene.frame(0).polygons) box.add(polygon.bounds);
  for (const Light& light : scene.lights)
    for (const Vec3& v : light.polygon) box.add(v);
  return box;
}

}  // namespace

bool DiscontinuityMesher::Impl::isConvex(const ScenePolygon& polygon) {
  const int axis = dominantAxis(polygon.normal);
  const auto points = dropAxis(polygon.vertices, axis);
  const std::size_t n = points.size();
  CGAL::Orientation turn = CGAL::COLLINEAR;
  for (std::size_t i = 0; i < n; ++i) {
    const CGAL::Orientation o = CGAL::orientation(points[i], points[(i + 1) % n], points[(i + 2) % n]);
    if (o == CGAL::COLLINEAR) continue;
    if (turn != CGAL::COLLINEAR && o != turn) return false;
    turn = o;
  }
  return true;
}

DiscontinuityMesher::Impl::Impl(const Scene& s, const FrameGeometry& f, MesherOptions o)
    : scene(s), frame(f), options(o), topology(s, f), grid(sceneBounds(s, f), o.gridResolution) {
  reach = 2.0 * grid.bounds().diagonal();
  triangles.resize(frame.polygons.size());
  polygonConvex.assign(frame.polygons.size(), false);
  for (const Light& light : scene.lights) {
    LightFrame lf;
    const PolygonPlane plane = polygonPlane(light.polygon);
    lf.chart = PlaneChart(plane.normal, plane.centroid);
    lf.vertices = light.polygon;
    for (const Vec3& v : light.polygon) lf.exactVertices.push_back(toExact(v));
    lf.polygonInPlane.assign(frame.polygons.size(), false);
    lf.polygonNearLight.assign(frame.polygons.size(), false);
    lights.push_back(std::move(lf));
  }
  for (const ScenePolygon& polygon : frame.polygons) placePolygon(polygon);
  refreshLightCuts();
  meshes.reserve(frame.polygons.size());
  for (const ScenePolygon& polygon : frame.polygons) meshes.emplace_back(polygon);
  pending.resize(frame.polygons.size());
  analyse(frame);
}

void DiscontinuityMesher::Impl::analyse(const FrameGeometry& of, const FrameGeometry* after) {
  const auto start = std::chrono::steady_clock::now();
  bool anyDynamic = false;
  for (const SceneObject& object : scene.objects) anyDynamic = anyDynamic || object.dynamic;
  incrementalStructures = options.keepHiddenSurfaces && (anyDynamic || options.keepForEditing);
  SceneAnalysisRequest request;
  request.lights = options.lights;
  request.receivers = options.receivers;
  // A receiver that may still move can enter any polygon's shadow later.
  request.silentOccluders = !incrementalStructures;
  if (!options.sceneAnalysis) analysis = SceneAnalysis::withoutSkips(scene, of, request);
  else if (after) analysis = SceneAnalysis(scene, of, request, previousAnalysis, *after);
  else analysis = SceneAnalysis(scene, of, request);
  stats.secondsAnalysis = secondsSince(start);
  stats.incrementalStructures = incrementalStructures;
}

bool DiscontinuityMesher::Impl::silentFeature(int lightId, const std::vector<int>& polygons) const {
  for (int polygonId : polygons)
    if (!analysis.casts(lightId, polygonId)) return true;
  return false;
}

bool DiscontinuityMesher::Impl::wantsHorizon(int lightId, int receiverId) const {
  return wantsHorizon(lightId, receiverId, analysis);
}

bool DiscontinuityMesher::Impl::wantsHorizon(int lightId, int receiverId, const SceneAnalysis& under) const {
  // Unseen by this light but lit by another: its edges there are kept, so
  // that the mesh stays the one without skips (they change no value).
  const ReceiverLighting lighting = under.lighting(lightId, receiverId);
  return !options.boundariesOnly && (lighting == ReceiverLighting::Shadowed ||
                                     (lighting == ReceiverLighting::Unseen && under.seenByAnyLight(receiverId)));
}

bool DiscontinuityMesher::Impl::supportsLight(int lightId, const ExactPoint3& apex, const ExactPoint3& a,
                                              const ExactPoint3& b) const {
  bool above = false, below = false;
  for (const ExactPoint3& v : lights[lightId].exactVertices) {
    const CGAL::Orientation o = CGAL::orientation(apex, a, b, v);
    above = above || o == CGAL::POSITIVE;
    below = below || o == CGAL::NEGATIVE;
  }
  return !(above && below);
}

void DiscontinuityMesher::Impl::placePolygon(const ScenePolygon& polygon) {
  std::vector<ExactTriangle>& list = triangles[polygon.id];
  list.clear();
  int index = 0;
  const std::vector<std::array<int, 3>> corners = triangulatePolygon(polygon.vertices, polygon.normal);
  for (const auto& t : corners)
    list.push_back({polygon.id, index++, toExact(polygon.vertices[t[0]]), toExact(polygon.vertices[t[1]]),
                    toExact(polygon.vertices[t[2]]), polygon.vertices[t[0]], polygon.vertices[t[1]],
                    polygon.vertices[t[2]], polygon.normal, polygon.vertices.front()});
  // Diagonals: an edge of two triangles, (i, j) in one and (j, i) in the other.
  for (std::size_t s = 0; s < corners.size(); ++s)
    for (int i = 0; i < 3; ++i) {
      const int p = corners[s][i], q = corners[s][(i + 1) % 3];
      for (std::size_t o = 0; o < corners.size() && !list[s].across[i]; ++o) {
        if (o == s) continue;
        for (int j = 0; j < 3; ++j)
          if (corners[o][j] == q && corners[o][(j + 1) % 3] == p) {
            list[s].across[i] = toExact(polygon.vertices[corners[o][(j + 2) % 3]]);
            break;
          }
      }
    }
  grid.removePolygon(polygon.id);
  grid.insertPolygon(polygon.id, polygon.vertices);
  polygonConvex[polygon.id] = list.size() + 2 == polygon.vertices.size() && isConvex(polygon);
  const double inPlaneTolerance = 1e-9 * scene.size;
  for (std::size_t l = 0; l < lights.size(); ++l) {
    const PolygonPlane plane = polygonPlane(scene.lights[l].polygon);
    bool inPlane = true;
    for (const Vec3& v : polygon.vertices)
      inPlane = inPlane && std::fabs(signedPlaneDistance(v, plane)) <= inPlaneTolerance;
    lights[l].polygonInPlane[polygon.id] = inPlane;
    // How close the light comes to the polygon's plane on its front side
    // (see cast: far reached polygons).
    const PolygonPlane own = polygonPlane(polygon.vertices);
    double nearest = HUGE_VAL, farthest = -HUGE_VAL;
    for (const Vec3& v : scene.lights[l].polygon) {
      const double d = signedPlaneDistance(v, own);
      nearest = std::min(nearest, d);
      farthest = std::max(farthest, d);
    }
    lights[l].polygonNearLight[polygon.id] = farthest > 0 && nearest <= kNearLight * scene.size;
    lights[l].nearLightStale = true;
  }
}

std::vector<int> DiscontinuityMesher::Impl::voxelsOfRegion(const std::vector<std::vector<Vec3>>& region) const {
  std::vector<int> voxels;
  for (const auto& piece : region) {
    if (piece.empty()) {  // everywhere (fanRegion)
      voxels.resize(grid.voxelCount());
      for (int i = 0; i < grid.voxelCount(); ++i) voxels[i] = i;
      return voxels;
    }
    const auto v = grid.voxelsOfConvexPolygon(piece);
    voxels.insert(voxels.end(), v.begin(), v.end());
  }
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  return voxels;
}

std::vector<const ExactTriangle*> DiscontinuityMesher::Impl::blockersIn(const std::vector<int>& voxels, int lightId,
                                                                         const std::vector<int>* also) const {
  std::vector<int> polygons = grid.polygonsNear(voxels);
  if (also && !also->empty()) {
    std::vector<int> both;
    std::set_union(polygons.begin(), polygons.end(), also->begin(), also->end(), std::back_inserter(both));
    polygons.swap(both);
  }
  std::vector<const ExactTriangle*> blockers;
  for (int polygonId : polygons) {
    if (lights[lightId].polygonInPlane[polygonId]) continue;
    for (const ExactTriangle& t : triangles[polygonId]) blockers.push_back(&t);
  }
  return blockers;
}

std::vector<std::vector<Vec3>> fanRegion(const Vec3& apex, const Vec3& a, const Vec3& b, double reach, bool away) {
  const double length = away ? reach : std::max(norm(a - apex), norm(b - apex)) + reach;
  const double sign = away ? -1.0 : 1.0;
  const Vec3 ab = b - a;
  const double ab2 = dot(ab, ab);
  if (!(ab2 > 0)) return {{apex, apex + (a - apex) * sign * (length / std::max(norm(a - apex), 1e-300))}};
  // The foot of the apex on the segment's line; each direction is
  // cos θ·(towards the foot) + sin θ·(along the segment), θ = atan2(s, h) for
  // the point s along the line from the foot, h the apex's distance to it.
  const double tf = dot(apex - a, ab) / ab2;
  const Vec3 foot = a + ab * tf;
  const double h = norm(foot - apex);
  const Vec3 u = ab / std::sqrt(ab2);
  // The apex on the segment's line to within rounding: the fan may span
  // half a plane whose tilt about the line the doubles do not know (an
  // occluder corner 1.4e-14 below a light chord: its rays reach the floor
  // straight down): everywhere.
  if (!(h > 1e-12 * std::sqrt(ab2))) return {{}};
  const Vec3 toFoot = (foot - apex) / h;
  const double sa = (0.0 - tf) * std::sqrt(ab2), sb = (1.0 - tf) * std::sqrt(ab2);
  const double theta0 = std::atan2(sa, h), theta1 = std::atan2(sb, h);
  const int pieces = std::max(1, static_cast<int>(std::ceil((theta1 - theta0) / (M_PI / 4))));
  const double step = (theta1 - theta0) / pieces;
  const double out = length / std::cos(0.5 * step);  // the far side holds the arc
  auto direction = [&](double theta) { return (toFoot * std::cos(theta) + u * std::sin(theta)) * sign; };
  std::vector<std::vector<Vec3>> region;
  for (int i = 0; i < pieces; ++i)
    region.push_back({apex, apex + direction(theta0 + step * i) * out, apex + direction(theta0 + step * (i + 1)) * out});
  return region;
}

std::vector<std::vector<Vec3>> bothNappesRegion(const Vec3& apex, const Vec3& a, const Vec3& b, double reach) {
  std::vector<std::vector<Vec3>> region = fanRegion(apex, a, b, reach, false);
  for (auto& piece : fanRegion(apex, a, b, std::max(norm(a - apex), norm(b - apex)) + reach, true))
    region.push_back(std::move(piece));
  return region;
}

Box3 linesBeyondBox(const std::vector<Vec3>& origins, const std::vector<Vec3>& through, double reach, bool wide) {
  Box3 box;
  for (const Vec3& p : through) box.add(p);
  std::vector<Vec3> directions;
  for (const Vec3& o : origins)
    for (const Vec3& p : through) directions.push_back(normalized(p - o));
  double c = 1.0;
  for (std::size_t i = 0; i < directions.size(); ++i)
    for (std::size_t j = i + 1; j < directions.size(); ++j) c = std::min(c, dot(directions[i], directions[j]));
  Box3 spread;
  spread.add(Vec3{});
  if (wide || !(c > 0.25)) {
    spread.add(Vec3{-reach, -reach, -reach});
    spread.add(Vec3{reach, reach, reach});
  } else {
    for (const Vec3& d : directions) spread.add(d * (reach / std::sqrt(c)));
  }
  box.lo = box.lo + spread.lo;
  box.hi = box.hi + spread.hi;
  return box;
}

std::vector<std::vector<Vec3>> PencilSpan::region(double reach) const {
  switch (kind) {
    case Kind::Beyond:
      return fanRegion(apex, a, b, reach, false);
    case Kind::Behind: {
      std::vector<std::vector<Vec3>> fan = fanRegion(apex, a, b, reach, true);
      fan.push_back({a, b, apex});
      return fan;
    }
    case Kind::Both:
      break;
  }
  return bothNappesRegion(apex, a, b, reach);
}

double PencilSpan::beyond(double reach) const {
  // The fan towards [a, b] runs `reach` past its farther end (fanRegion);
  // Behind holds only the triangle on that side.
  return kind == Kind::Behind ? 0.0 : std::max(norm(a - apex), norm(b - apex)) + reach;
}

double PencilSpan::behind(double reach) const {
  switch (kind) {
    case Kind::Beyond:
      return 0.0;
    case Kind::Behind:
      return reach;
    case Kind::Both:
      break;
  }
  return std::max(norm(a - apex), norm(b - apex)) + reach;  // bothNappesRegion's far nappe
}

void DiscontinuityMesher::Impl::cast(DiscontinuitySurface surface, const Pencil& given, const PencilSpan& span,
                                     int ownPolygon) {
  // The generators' own convex faces meet the lines only at the generator
  // (a plane polygon, by the contract): left out, so that the second
  // triangle of a face whose corners are coplanar only to within rounding
  // cannot block a sliver of the pencil (as the EEE casts do).
  std::vector<int> own;
  if (given.inPlaneFace.empty()) {
    for (int v : surface.generators.vertices)
      for (int polygonId : topology.vertices()[v].polygons) own.push_back(polygonId);
    for (int e : surface.generators.edges)
      for (int polygonId : topology.edges()[e].polygons) own.push_back(polygonId);
    std::sort(own.begin(), own.end());
  }
  // Where a truncated cast's frontier stays inside the lines its blockers
  // cover, every cut it left out lies beyond what its lines reach: its
  // pieces are final (sweep: pieces depend only on cuts inside the
  // frontier). One rule reaches farther: past a polygon A exempt from
  // hiding B (A on or behind B's plane within the hiding slack) a line goes
  // on to B. A receiving B faces the line's light point O, so along the line
  // B's plane distance falls from d(O) > 0 through at most the slack at A to
  // 0 at B: B lies at most slack·|OB|/d(O) past A. With every polygon whose
  // plane passes within kNearLight·size of the light always a blocker, that
  // is at most (slack/kNearLight)·|OB| ≤ 1e-6 of the longest line: the
  // margin below (1e-5 of it) keeps B inside the covered lines.
  const bool truncate = !incrementalStructures && options.firstCastReach > 0.0;
  double castReach = truncate ? std::min(reach, options.firstCastReach * grid.bounds().diagonal()) : reach;
  LightFrame& light = lights[surface.lightId];
  if (truncate && light.nearLightStale) {
    light.nearLightPolygons.clear();
    for (std::size_t id = 0; id < light.polygonNearLight.size(); ++id)
      if (light.polygonNearLight[id]) light.nearLightPolygons.push_back(static_cast<int>(id));
    light.nearLightStale = false;
  }
  const double longestLine = reach;  // 2 × the grid's diagonal: the lights lie in the grid (sceneBounds)
  auto blockersOf = [&](const std::vector<int>& voxels, bool truncated) {
    std::vector<const ExactTriangle*> blockers =
        blockersIn(voxels, surface.lightId, truncated ? &light.nearLightPolygons : nullptr);
    blockers.erase(std::remove_if(blockers.begin(), blockers.end(),
                                  [&](const ExactTriangle* t) {
                                    return t->polygonId == ownPolygon ||
                                           (polygonConvex[t->polygonId] &&
                                            std::binary_search(own.begin(), own.end(), t->polygonId));
                                  }),
                   blockers.end());
    return blockers;
  };
  Pencil pencil = given;
  std::vector<int> voxels;
  PencilCastResult result;
  while (true) {
    const std::vector<std::vector<Vec3>> region = span.region(castReach);
    if (castReach < reach && std::any_of(region.begin(), region.end(), [](const auto& piece) { return piece.empty(); }))
      castReach = reach;  // everywhere at any reach: nothing to save
    pencil.reach = castReach;
    voxels = voxelsOfRegion(region);
    result = castPencil(pencil, blockersOf(voxels, castReach < reach), hidingExemption(), incrementalStructures);
    if (castReach >= reach) break;
    auto within = [&](double extent, double covered) { return extent <= covered * (1.0 - 1e-6) - 1e-5 * longestLine; };
    const PencilFrontier& f = result.frontier;
    if (!f.everywhere && !f.endless && (f.beyondReach == 0.0 || within(f.beyondReach, span.beyond(castReach))) &&
        (f.behindReach == 0.0 || within(f.behindReach, span.behind(castReach)))) {
      ++stats.castsShort;
      break;
    }
    ++stats.castsWidened;
    castReach = std::min(reach, 4.0 * castReach);
  }
  pencil.reach = reach;
  ++stats.surfacesCast;
  surface.intersections.clear();
  if (incrementalStructures)
    for (const SurfaceIntersection& i : result.intersections) surface.intersections.push_back({i.polygonId, i.triangle});
  surface.pieces = std::move(result.pieces);
  registerSurface(std::move(surface), voxels, std::move(pencil), std::move(result.frontier));
}

int DiscontinuityMesher::Impl::registerSurface(DiscontinuitySurface surface, const std::vector<int>& voxels,
                                               std::optional<Pencil> pencil, PencilFrontier frontier) {
  if (surface.pieces.empty() && !options.keepHiddenSurfaces) return -1;  // hidden everywhere: nothing to keep
  if (!incrementalStructures) {  // a frame that will not move: what only an update reads is not kept
    if (surface.pieces.empty()) return -1;
    std::vector<IntersectedTriangle>().swap(surface.intersections);
    frontier = PencilFrontier{};
  }
  std::vector<int>& objects = surface.objects;
  objects.clear();
  for (int v : surface.generators.vertices) objects.push_back(objectOfVertex(v));
  for (int e : surface.generators.edges) objects.push_back(objectOfEdge(e));
  if (surface.generators.cutPolygon >= 0) objects.push_back(frame.polygons[surface.generators.cutPolygon].objectIndex);
  if (surface.receiverPlane >= 0) objects.push_back(frame.polygons[surface.receiverPlane].objectIndex);
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  surface.dynamic = false;
  for (int o : objects) surface.dynamic = surface.dynamic || isDynamic(o);
  surface.removed = false;
  int id;
  if (!freeSurfaceIds.empty()) {
    id = freeSurfaceIds.back();
    freeSurfaceIds.pop_back();
  } else {
    id = static_cast<int>(surfaces.size());
    surfaces.emplace_back();
    pencils.emplace_back();
    frontiers.emplace_back();
    eeeRuns.emplace_back();
  }
  surface.id = id;
  if (!voxels.empty() && incrementalStructures) grid.addSurface(voxels, id);
  queuePieces(surface);
  surfaces[id] = std::move(surface);
  pencils[id] = std::move(pencil);
  frontiers[id] = std::move(frontier);
  eeeRuns[id].reset();
  return id;
}

void DiscontinuityMesher::Impl::retireSurfaces(const std::vector<int>& ids) {
  grid.removeSurfaces(ids);
  for (int id : ids) {
    DiscontinuitySurface& surface = surfaces[id];
    if (surface.removed) continue;
    surface = DiscontinuitySurface{};
    surface.id = id;
    surface.removed = true;
    pencils[id].reset();
    frontiers[id] = PencilFrontier{};
    eeeRuns[id].reset();
    freeSurfaceIds.push_back(id);
  }
}

void DiscontinuityMesher::Impl::queuePieces(const DiscontinuitySurface& surface) {
  const ReceiverPiece* previous = nullptr;  // the last piece queued
  for (const ReceiverPiece& piece : surface.pieces) {
    if (!analysis.receiverAsked(piece.receiverId)) {
      ++stats.skips.piecesOnReceiversNotAsked;
      previous = nullptr;
      continue;
    }
    const PlaneChart& chart = meshes[piece.receiverId].chart();
    std::vector<SourcedSegment>& queue = pending[piece.receiverId];
    const bool continues = previous && previous->receiverId == piece.receiverId && previous->b.id() == piece.a.id() &&
                           !queue.empty() && queue.back().source.surfaceId == surface.id;
    if (surface.straightTrace && continues) {
      queue.back().b = chart.toChart(piece.b);  // straight on (DiscontinuitySurface::straightTrace)
    } else {
      queue.push_back({chart.toChart(piece.a), chart.toChart(piece.b), {surface.id, surface.type, surface.lightId}});
    }
    previous = &piece;
  }
}

void DiscontinuityMesher::Impl::clipToFront(ExactPoint3& a, ExactPoint3& b, const ExactFT& fa, const ExactFT& fb) {
  if (CGAL::sign(fa) == CGAL::NEGATIVE) a = lerp(a, b, fa / (fa - fb));
  else if (CGAL::sign(fb) == CGAL::NEGATIVE) b = lerp(a, b, fa / (fa - fb));
}

void DiscontinuityMesher::Impl::castLightVertexSurfaces(int lightId) {
  if (!castsFor(lightId)) return;
  const LightFrame& light = lights[lightId];
  for (int k = 0; k < static_cast<int>(light.vertices.size()); ++k) {
    DiscontinuitySurface prototype;
    prototype.type = EventType::EvLightVertex;
    prototype.lightId = lightId;
    prototype.generators.lightVertex = k;
    castApexEvents(prototype, light.exactVertices[k]);
  }
}

void DiscontinuityMesher::Impl::castApexEvents(const DiscontinuitySurface& prototype, const ExactPoint3& apex) {
  const int lightId = prototype.lightId;
  const LightFrame& light = lights[lightId];
  const int cutPolygon = prototype.generators.cutPolygon;
  const int cutObject = cutPolygon >= 0 ? frame.polygons[cutPolygon].objectIndex : -1;
  const Vec3 v = toVec3(apex);
  for (int e = 0; e < topology.edgeCount(); ++e) {
    const TopologyEdge& edge = topology.edges()[e];
    if (!scope.wants(edge.object) && !(cutObject >= 0 && scope.wants(cutObject))) continue;
    if (edge.polygons.empty() || inLightPlane(lightId, edge.polygons)) continue;
    // A cut's own polygon: its edges and the cut's end span its plane (face-plane events).
    if (cutPolygon >= 0 && std::count(edge.polygons.begin(), edge.polygons.end(), cutPolygon)) continue;
    if (silentFeature(lightId, edge.polygons)) {
      ++stats.skips.featuresOfSilentPolygons;
      continue;
    }
    ExactPoint3 a = toExact(topology.vertices()[edge.v0].position);
    ExactPoint3 b = toExact(topology.vertices()[edge.v1].position);
    const ExactFT fa = light.chart.plane()(a), fb = light.chart.plane()(b);
    if (CGAL::sign(fa) != CGAL::POSITIVE && CGAL::sign(fb) != CGAL::POSITIVE) continue;
    if (CGAL::collinear(apex, a, b)) continue;
    if (!planeTangentAtEdge(topology, frame, e, apex)) continue;
    if (options.boundariesOnly && !supportsLight(lightId, apex, a, b)) {
      ++stats.skips.evNotExtremal;
      continue;
    }
    clipToFront(a, b, fa, fb);
    DiscontinuitySurface surface = prototype;
    surface.generators.edges = {e};
    Pencil pencil;
    pencil.apex = apex;
    pencil.from = a;
    pencil.to = b;
    pencil.light = Pencil::Light::AtApex;
    const Vec3 da = toVec3(a), db = toVec3(b);
    cast(std::move(surface), pencil, {PencilSpan::Kind::Beyond, v, da, db});
  }
}

std::vector<std::pair<ExactFT, ExactFT>> DiscontinuityMesher::Impl::outlineRuns(int w, const ExactPoint3& a, const ExactPoint3& b) const {
  std::vector<ExactFT> ts = outlineChanges(topology, frame, w, a, b);
  ts.insert(ts.begin(), ExactFT(0));
  ts.push_back(ExactFT(1));
  std::vector<std::pair<ExactFT, ExactFT>> runs;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    if (!isOutlineVertex(topology, frame, w, lerp(a, b, (ts[i] + ts[i + 1]) / 2))) continue;
    if (!runs.empty() && runs.back().second == ts[i]) runs.back().second = ts[i + 1];
    else runs.emplace_back(ts[i], ts[i + 1]);
  }
  return runs;
}

void DiscontinuityMesher::Impl::castLightEdgeSurfaces(int lightId) {
  if (!castsFor(lightId)) return;
  const LightFrame& light = lights[lightId];
  const int n = static_cast<int>(light.vertices.size());
  for (int k = 0; k < n; ++k) {
    DiscontinuitySurface prototype;
    prototype.type = EventType::EvLightEdge;
    prototype.lightId = lightId;
    prototype.generators.lightEdge = k;
    castSegmentEvents(prototype, light.exactVertices[k], light.exactVertices[(k + 1) % n]);
  }
}

void DiscontinuityMesher::Impl::castSegmentEvents(const DiscontinuitySurface& prototype, const ExactPoint3& e0,
                                                  const ExactPoint3& e1) {
  const int lightId = prototype.lightId;
  const LightFrame& light = lights[lightId];
  const int cutPolygon = prototype.generators.cutPolygon;
  const int cutObject = cutPolygon >= 0 ? frame.polygons[cutPolygon].objectIndex : -1;
  for (int w = 0; w < topology.vertexCount(); ++w) {
    const TopologyVertex& vertex = topology.vertices()[w];
    if (vertex.polygons.empty()) continue;
    if (!scope.wants(vertex.object) && !(cutObject >= 0 && scope.wants(cutObject))) continue;
    if (cutPolygon >= 0 && std::count(vertex.polygons.begin(), vertex.polygons.end(), cutPolygon)) continue;
    if (silentFeature(lightId, vertex.polygons)) {
      ++stats.skips.featuresOfSilentPolygons;
      continue;
    }
    const ExactPoint3 pw = toExact(vertex.position);
    if (CGAL::sign(light.chart.plane()(pw)) != CGAL::POSITIVE) continue;
    if (CGAL::collinear(e0, e1, pw)) continue;
    for (const auto& [from, to] : outlineRuns(w, e0, e1)) {
      DiscontinuitySurface surface = prototype;
      surface.generators.vertices = {w};
      Pencil pencil;
      pencil.apex = pw;
      pencil.from = lerp(e0, e1, from);
      pencil.to = lerp(e0, e1, to);
      pencil.light = Pencil::Light::AtParameter;
      const Vec3 v0 = toVec3(pencil.from), v1 = toVec3(pencil.to);
      const Vec3& p = vertex.position;
      cast(std::move(surface), pencil, {PencilSpan::Kind::Behind, p, v0, v1});
    }
  }
}

std::vector<int> DiscontinuityMesher::Impl::edgesNear(const std::vector<int>& voxels) const {
  std::vector<int> edges;
  for (int polygonId : grid.polygonsNear(voxels))
    for (int i = 0; i < topology.polygonSize(polygonId); ++i) edges.push_back(topology.polygonEdge(polygonId, i));
  sortUnique(edges);
  return edges;
}

std::vector<int> DiscontinuityMesher::Impl::verticesNear(const std::vector<int>& voxels) const {
  std::vector<int> vertices;
  for (int polygonId : grid.polygonsNear(voxels))
    for (int i = 0; i < topology.polygonSize(polygonId); ++i) vertices.push_back(topology.polygonVertex(polygonId, i));
  sortUnique(vertices);
  return vertices;
}

// Every line through the light, W and E meets them in the order light, E, W
// (then E's point lies in the box of the light and W) or light, W, E (W in
// the box of the light and E). The full build looks for E near each W's box
// and W near each E's box. An update looks only from the moved features, so
// it also needs the far side: the features beyond a moved W (or E) seen
// from the light lie in the box of its shadow frustum. Either way every pair
// with a line is found; a pair without one casts nothing.
void DiscontinuityMesher::Impl::castNonEmitterSurfaces(int lightId, std::set<EeeKey>& eee) {
  if (!castsFor(lightId) || options.boundariesOnly) return;
  const LightFrame& light = lights[lightId];
  Box3 lightBox;
  for (const Vec3& v : light.vertices) lightBox.add(v);
  auto shaftBox = [&](std::initializer_list<Vec3> points) {
    Box3 box = lightBox;
    for (const Vec3& p : points) box.add(p);
    return box;
  };
  // The lines from the light through p (or a segment), beyond it.
  auto frustumBox = [&](std::vector<Vec3> points) {
    return linesBeyondBox(light.vertices, points, reach, !allInFront(lightId, points));
  };
  if (scope.everything()) {
    castAllNonEmitterPairs(lightId, eee);
    return;
  }
  // Sorted and unique as a set would keep them; a vector sorted once costs
  // a fraction of the set's node per pair (a moved box's frusta in a
  // crowded scene hold a hundred thousand).
  std::vector<std::pair<int, int>> pairs;
  for (int w = 0; w < topology.vertexCount(); ++w) {
    const TopologyVertex& vertex = topology.vertices()[w];
    if (vertex.polygons.empty() || !scope.wants(vertex.object)) continue;
    if (CGAL::sign(light.chart.plane()(toExact(vertex.position))) != CGAL::POSITIVE) continue;
    for (int e : edgesNear(grid.voxelsOfBox(shaftBox({vertex.position})))) pairs.emplace_back(w, e);
    if (!scope.everything())
      for (int e : edgesNear(grid.voxelsOfBox(frustumBox({vertex.position})))) pairs.emplace_back(w, e);
  }
  for (int e = 0; e < topology.edgeCount(); ++e) {
    const TopologyEdge& edge = topology.edges()[e];
    if (!scope.wants(edge.object)) continue;
    const Vec3& a = topology.vertices()[edge.v0].position;
    const Vec3& b = topology.vertices()[edge.v1].position;
    for (int w : verticesNear(grid.voxelsOfBox(shaftBox({a, b})))) pairs.emplace_back(w, e);
    if (!scope.everything())
      for (int w : verticesNear(grid.voxelsOfBox(frustumBox({a, b})))) pairs.emplace_back(w, e);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  // As in a full build, E must meet W's light cone (the pyramid or beyond):
  // a pair that meets neither has no critical line, and W behind the light
  // has no cone.
  const double margin = 1e-9 * scene.size;
  std::map<int, std::optional<LightCone>> cones;
  for (const auto& [w, e] : pairs) {
    auto [cone, fresh] = cones.try_emplace(w);
    const Vec3& p = topology.vertices()[w].position;
    if (fresh && CGAL::sign(light.chart.plane()(toExact(p))) == CGAL::POSITIVE)
      cone->second.emplace(light.vertices, p, margin);
    if (!cone->second) continue;
    const Vec3& a = topology.vertices()[topology.edges()[e].v0].position;
    const Vec3& b = topology.vertices()[topology.edges()[e].v1].position;
    if (!cone->second->mayMeetPyramid(a, b) && !cone->second->mayMeetBeyond(a, b)) continue;
    castNonEmitter(lightId, w, e, eee);
  }
}

// A full build streams its pairs instead of collecting them in a set: in a
// cluttered scene the boxes hold millions of pairs (quadratic in the
// polygons), of which a few thousand have a line. E must meet W's light
// cone (LightCone): the pyramid between the light and W, found from W's
// box, or the cone beyond W, found from E's box. A pair in both is cast
// from W's side only, decided by the same double test.
void DiscontinuityMesher::Impl::castAllNonEmitterPairs(int lightId, std::set<EeeKey>& eee) {
  const LightFrame& light = lights[lightId];
  Box3 lightBox;
  for (const Vec3& v : light.vertices) lightBox.add(v);
  const double margin = 1e-9 * scene.size;
  std::vector<std::optional<LightCone>> cones(topology.vertexCount());
  for (int w = 0; w < topology.vertexCount(); ++w) {
    const TopologyVertex& vertex = topology.vertices()[w];
    if (vertex.polygons.empty()) continue;
    if (CGAL::sign(light.chart.plane()(toExact(vertex.position))) != CGAL::POSITIVE) continue;
    cones[w].emplace(light.vertices, vertex.position, margin);
  }
  auto ends = [&](int e) {
    const TopologyEdge& edge = topology.edges()[e];
    return std::make_pair(topology.vertices()[edge.v0].position, topology.vertices()[edge.v1].position);
  };
  // A degenerate cone (W a hair in front of the light's plane) meets every
  // segment: its pairs from W's box are remembered so E's side skips them.
  std::vector<std::vector<int>> fromDegenerate(topology.vertexCount());
  const double vertices = std::max(1, topology.vertexCount()), edges = std::max(1, topology.edgeCount());
  for (int w = 0; w < topology.vertexCount(); ++w) {
    if (w % 256 == 0) castingProgress(lightId, 2 + 0.4 * w / vertices);
    if (!cones[w]) continue;
    Box3 box = lightBox;
    box.add(topology.vertices()[w].position);
    for (int e : edgesNear(grid.voxelsOfBox(box))) {
      const auto [a, b] = ends(e);
      if (!cones[w]->mayMeetPyramid(a, b)) continue;
      if (cones[w]->degenerate()) fromDegenerate[w].push_back(e);  // edgesNear is sorted
      castNonEmitter(lightId, w, e, eee);
    }
  }
  for (int e = 0; e < topology.edgeCount(); ++e) {
    if (e % 256 == 0) castingProgress(lightId, 2.4 + 0.4 * e / edges);
    const auto [a, b] = ends(e);
    Box3 box = lightBox;
    box.add(a);
    box.add(b);
    for (int w : verticesNear(grid.voxelsOfBox(box))) {
      if (!cones[w] || !cones[w]->mayMeetBeyond(a, b)) continue;
      if (cones[w]->degenerate() ? std::binary_search(fromDegenerate[w].begin(), fromDegenerate[w].end(), e)
                                 : cones[w]->mayMeetPyramid(a, b))
        continue;  // cast from W's box
      castNonEmitter(lightId, w, e, eee);
    }
  }
}

void DiscontinuityMesher::Impl::castNonEmitter(int lightId, int w, int e, std::set<EeeKey>& eee) {
  const LightFrame& light = lights[lightId];
  const TopologyEdge& edge = topology.edges()[e];
  if (edge.v0 == w || edge.v1 == w) return;
  const TopologyVertex& vertex = topology.vertices()[w];
  if (vertex.polygons.empty() || edge.polygons.empty()) return;
  if (inLightPlane(lightId, vertex.polygons) || inLightPlane(lightId, edge.polygons)) return;
  // A silent W casts nothing itself, but the pair's EEV lines still bound
  // the EEE families of E with an edge at W, and such an edge can shadow an
  // asked-for receiver where W cannot (a chair leg's top corner, hidden
  // under its seat, above a leg edge that shadows the floor: session 26,
  // clutter-1000 with --receivers 0 lacked those families).
  const bool vertexSilent = silentFeature(lightId, vertex.polygons);
  auto edgeAtVertexCasts = [&] {
    return std::any_of(vertex.edges.begin(), vertex.edges.end(),
                       [&](int e1) { return !silentFeature(lightId, topology.edges()[e1].polygons); });
  };
  if (silentFeature(lightId, edge.polygons) || (vertexSilent && !edgeAtVertexCasts())) {
    ++stats.skips.featuresOfSilentPolygons;
    return;
  }
  ++stats.skips.nonEmitterPairsConsidered;
  const ExactPoint3 pw = toExact(vertex.position);
  ExactPoint3 a = toExact(topology.vertices()[edge.v0].position), b = toExact(topology.vertices()[edge.v1].position);
  if (CGAL::sign(light.chart.plane()(pw)) != CGAL::POSITIVE) return;
  const ExactFT fa = light.chart.plane()(a), fb = light.chart.plane()(b);
  if (CGAL::sign(fa) != CGAL::POSITIVE && CGAL::sign(fb) != CGAL::POSITIVE) return;
  if (CGAL::collinear(pw, a, b)) return;
  // The plane must cut the light: light vertices strictly on both sides.
  const ExactPlane3 plane(pw, a, b);
  if (!planeCutsLight(plane, light.exactVertices)) return;
  clipToFront(a, b, fa, fb);
  // Lines of the plane through W and a point of E form a double wedge; the
  // pair has critical lines only if the light's chord in the plane meets it.
  // Side of X about the lines W–a and W–b; X is in the wedge when they differ
  // (or vanish); outside, both name the same half of the complement.
  const ExactVector3 normal = CGAL::cross_product(a - pw, b - pw);
  auto sideOf = [&](const ExactPoint3& from, const ExactPoint3& x) {
    return CGAL::sign(CGAL::cross_product(from - pw, x - pw) * normal);
  };
  auto inWedge = [&](const ExactPoint3& x) { return sideOf(a, x) * sideOf(b, x) != CGAL::POSITIVE; };
  const int n = static_cast<int>(light.exactVertices.size());
  std::vector<ExactPoint3> chord;
  bool lineExists = false;
  for (int k = 0; k < n; ++k) {
    const ExactPoint3& l0 = light.exactVertices[k];
    const ExactPoint3& l1 = light.exactVertices[(k + 1) % n];
    const ExactFT s0 = plane.a() * l0.x() + plane.b() * l0.y() + plane.c() * l0.z() + plane.d();
    const ExactFT s1 = plane.a() * l1.x() + plane.b() * l1.y() + plane.c() * l1.z() + plane.d();
    if (CGAL::sign(s0) == CGAL::ZERO) chord.push_back(l0);
    if (CGAL::sign(s0) * CGAL::sign(s1) != CGAL::NEGATIVE) continue;
    const ExactPoint3 cut = lerp(l0, l1, s0 / (s0 - s1));
    chord.push_back(cut);
    // An EEV line (light edge k, W, E) bounds the EEE families of light
    // edge k with an edge at W and E.
    if (inWedge(cut)) {
      lineExists = true;
      for (int e1 : vertex.edges) eee.insert(eeeKey(lightId, k, e1, e));
    }
  }
  for (const ExactPoint3& x : chord) lineExists = lineExists || inWedge(x);
  if (!lineExists && chord.size() >= 2) {
    const CGAL::Sign s0 = sideOf(a, chord.front()), s1 = sideOf(a, chord.back());
    lineExists = s0 != s1;  // the chord passes from one half of the complement to the other
  }
  if (!lineExists) return;
  ++stats.skips.nonEmitterPairsWithLine;
  {  // the pair's EEV lines bound type 5 families, outline edges or not here
    EevPair pair{w, e, a, b, chord, {}};
    const std::vector<Vec3> generators{vertex.position, toVec3(a), toVec3(b)};
    pair.region = linesBeyondBox(light.vertices, generators, reach, !allInFront(lightId, generators));
    for (const Vec3& v : light.vertices) pair.region.add(v);
    // F's crossing lies on a line through W and a point of E: in the fan of
    // those lines, both nappes (far fewer voxels than the box of the region).
    collectEevTriples(lightId, w, e, a, b, plane, chord,
                      edgesNear(voxelsOfRegion(bothNappesRegion(vertex.position, toVec3(a), toVec3(b), reach))), false);
    eevPairs[lightId].push_back(std::move(pair));
  }
  if (vertexSilent) {
    ++stats.skips.featuresOfSilentPolygons;
    return;
  }
  if (!planeTangentAtEdge(topology, frame, e, vertex.position)) return;
  // W must be an outline corner seen along the line: split E where that can change.
  for (const auto& [from, to] : outlineRuns(w, a, b)) {
    DiscontinuitySurface surface;
    surface.type = EventType::EvNonEmitter;
    surface.lightId = lightId;
    surface.generators.vertices = {w};
    surface.generators.edges = {e};
    Pencil pencil;
    pencil.apex = pw;
    pencil.from = lerp(a, b, from);
    pencil.to = lerp(a, b, to);
    pencil.light = Pencil::Light::Crossing;
    pencil.lightPolygon = light.exactVertices;
    const Vec3 p = vertex.position, start = toVec3(pencil.from), end = toVec3(pencil.to);
    cast(std::move(surface), pencil, {PencilSpan::Kind::Both, p, start, end});
  }
}

std::vector<DiscontinuityMesher::Impl::EdgeCrossing> DiscontinuityMesher::Impl::edgeCrossings() {
  auto position = [&](int v) { return toExact(topology.vertices()[v].position); };
  auto occluding = [&](const TopologyEdge& edge) { return !edge.polygons.empty(); };
  // Each pair once, e0 < e1, with the crossing inside both (an end on the
  // other edge is a vertex's event).
  auto crossingOf = [&](int e0, int e1, std::vector<EdgeCrossing>& out) {
    const TopologyEdge& edge0 = topology.edges()[e0];
    const TopologyEdge& edge1 = topology.edges()[e1];
    if (edge1.object == edge0.object || !occluding(edge1)) return;
    const ExactPoint3 a0 = position(edge0.v0), b0 = position(edge0.v1);
    const ExactPoint3 a1 = position(edge1.v0), b1 = position(edge1.v1);
    if (CGAL::orientation(a0, b0, a1, b1) != CGAL::COPLANAR) return;
    const ExactKernel::Vector_3 d0 = b0 - a0, d1 = b1 - a1, n = CGAL::cross_product(d0, d1);
    if (n == CGAL::NULL_VECTOR) return;  // parallel
    const ExactFT nn = n * n;
    const ExactFT s0 = CGAL::cross_product(a1 - a0, d1) * n / nn;
    const ExactFT s1 = CGAL::cross_product(a1 - a0, d0) * n / nn;
    if (CGAL::sign(s0) != CGAL::POSITIVE || !(s0 < 1) || CGAL::sign(s1) != CGAL::POSITIVE || !(s1 < 1)) return;
    out.push_back({e0, e1, a0 + d0 * s0});
  };
  auto nearEdges = [&](const TopologyEdge& edge) {
    Box3 box;
    box.add(topology.vertices()[edge.v0].position);
    box.add(topology.vertices()[edge.v1].position);
    return edgesNear(grid.voxelsOfBox(box));
  };
  if (!staticEdgeCrossings) {
    std::vector<EdgeCrossing> found;
    for (int e0 = 0; e0 < topology.edgeCount(); ++e0) {
      const TopologyEdge& edge0 = topology.edges()[e0];
      if (!occluding(edge0) || isDynamic(edge0.object)) continue;
      for (int e1 : nearEdges(edge0))
        if (e1 > e0 && !isDynamic(topology.edges()[e1].object)) crossingOf(e0, e1, found);
    }
    staticEdgeCrossings = std::move(found);
  }
  // Pairs with a moving edge, from its side (a crossing pair finds each
  // other either way: both edges' polygons lie in the voxel of the crossing).
  std::vector<EdgeCrossing> crossings = *staticEdgeCrossings;
  for (int e = 0; e < topology.edgeCount(); ++e) {
    const TopologyEdge& edge = topology.edges()[e];
    if (!occluding(edge) || !isDynamic(edge.object)) continue;
    for (int other : nearEdges(edge)) {
      if (other == e || (isDynamic(topology.edges()[other].object) && other < e)) continue;
      if (!occluding(topology.edges()[other])) continue;
      crossingOf(std::min(e, other), std::max(e, other), crossings);
    }
  }
  std::sort(crossings.begin(), crossings.end(), [](const EdgeCrossing& x, const EdgeCrossing& y) {
    return x.e0 != y.e0 ? x.e0 < y.e0 : x.e1 < y.e1;
  });
  return crossings;
}

void DiscontinuityMesher::Impl::castCrossingPointSurfaces(int lightId) {
  // Where two occluder edges of different objects cross (a box's bottom edge
  // over the top edge of the box it rests on), their projections cross at
  // the image of that point Q from everywhere: Q is a corner of the union's
  // outline no polygon has. The EEE family of the two edges and a third
  // edge E2 degenerates to the pencil through Q over E2 (type 5).
  if (!castsFor(lightId) || options.boundariesOnly) return;
  const LightFrame& light = lights[lightId];
  auto position = [&](int v) { return toExact(topology.vertices()[v].position); };
  // An update casts only families with a moved edge: for a crossing of two
  // unmoved edges, the third must be a moved one.
  std::vector<int> allEdges(static_cast<std::size_t>(topology.edgeCount())), wantedEdges;
  for (int e = 0; e < topology.edgeCount(); ++e) {
    allEdges[static_cast<std::size_t>(e)] = e;
    if (scope.wants(topology.edges()[e].object)) wantedEdges.push_back(e);
  }
  for (const EdgeCrossing& crossing : edgeCrossings()) {
    const int e0 = crossing.e0, e1 = crossing.e1;
    const ExactPoint3& q = crossing.q;
    const TopologyEdge& edge0 = topology.edges()[e0];
    const TopologyEdge& edge1 = topology.edges()[e1];
    if (inLightPlane(lightId, edge0.polygons) || inLightPlane(lightId, edge1.polygons)) continue;
    if (CGAL::sign(light.chart.plane()(q)) != CGAL::POSITIVE) continue;
    if (silentFeature(lightId, edge0.polygons) || silentFeature(lightId, edge1.polygons)) continue;
    const Vec3 qd = toVec3(q);
    const bool pairWanted = scope.wantsAny({edge0.object, edge1.object});
    for (int e2 : pairWanted ? allEdges : wantedEdges) {
      if (e2 == e0 || e2 == e1) continue;
      const TopologyEdge& edge2 = topology.edges()[e2];
      if (!scope.wantsAny({edge0.object, edge1.object, edge2.object})) continue;
      if (edge2.polygons.empty() || inLightPlane(lightId, edge2.polygons)) continue;
      if (silentFeature(lightId, edge2.polygons)) continue;
      ExactPoint3 a = position(edge2.v0), b = position(edge2.v1);
      const ExactFT fa = light.chart.plane()(a), fb = light.chart.plane()(b);
      if (CGAL::sign(fa) != CGAL::POSITIVE && CGAL::sign(fb) != CGAL::POSITIVE) continue;
      if (CGAL::collinear(q, a, b)) continue;
      const ExactPlane3 plane(q, a, b);
      if (!planeCutsLight(plane, light.exactVertices)) continue;
      if (!planeTangentAtEdge(topology, frame, e2, q)) continue;
      clipToFront(a, b, fa, fb);
      // Along E2, Q is an outline corner where both crossing edges are
      // outline edges seen from the point: that changes only where the
      // point crosses a plane of their faces.
      std::vector<ExactFT> ts{ExactFT(0), ExactFT(1)};
      for (int e : {e0, e1})
        for (int polygonId : topology.edges()[e].polygons) {
          const auto& corners = triangles[polygonId];
          if (corners.empty()) continue;
          const ExactAffine f = affineOf(ExactPlane3(corners.front().a, corners.front().b, corners.front().c));
          const ExactFT ga = f(a), gb = f(b);
          if (CGAL::sign(ga) * CGAL::sign(gb) == CGAL::NEGATIVE) ts.push_back(ga / (ga - gb));
        }
      std::sort(ts.begin(), ts.end());
      ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
      for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
        const ExactPoint3 eye = lerp(a, b, (ts[i] + ts[i + 1]) / 2);
        if (!planeTangentAtEdge(topology, frame, e0, eye) || !planeTangentAtEdge(topology, frame, e1, eye)) continue;
        DiscontinuitySurface surface;
        surface.type = EventType::EeeOccluders;
        surface.lightId = lightId;
        surface.generators.edges = {e0, e1, e2};
        Pencil pencil;
        pencil.apex = q;
        pencil.from = lerp(a, b, ts[i]);
        pencil.to = lerp(a, b, ts[i + 1]);
        pencil.light = Pencil::Light::Crossing;
        pencil.lightPolygon = light.exactVertices;
        const Vec3 start = toVec3(pencil.from), end = toVec3(pencil.to);
        cast(std::move(surface), pencil, {PencilSpan::Kind::Both, qd, start, end});
      }
    }
  }
}

EeeKey DiscontinuityMesher::Impl::eeeKey(int light, int lightEdge, int e1, int e2) {
  return {light, lightEdge, std::min(e1, e2), std::max(e1, e2)};
}

void DiscontinuityMesher::Impl::collectVeeCandidates(int lightId, std::set<EeeKey>& eee) {
  if (!castsFor(lightId) || options.boundariesOnly) return;
  const LightFrame& light = lights[lightId];
  const std::vector<bool> mayBeOutline = mayBeOutlineEdges(lightId);
  const int count = static_cast<int>(light.vertices.size());
  for (int k = 0; k < count; ++k)
    collectVeeFrom(lightId, light.vertices[k], {k, (k + count - 1) % count}, -1, mayBeOutline, eee);
}

std::vector<bool> DiscontinuityMesher::Impl::mayBeOutlineEdges(int lightId) const {
  const LightFrame& light = lights[lightId];
  const int count = static_cast<int>(light.vertices.size());
  // An edge can be an outline edge seen from some light point when it is one
  // from a light vertex or a plane of its faces cuts the light (the status
  // changes only across those planes). A family's outline stretch can start
  // and end inside the light edge, at such planes, with its lines meeting
  // both edges all along: then only its end vertices' images find it.
  std::vector<bool> mayBeOutline(topology.edgeCount(), false);
  for (int e = 0; e < topology.edgeCount(); ++e) {
    for (int k = 0; k < count && !mayBeOutline[e]; ++k)
      mayBeOutline[e] = planeTangentAtEdge(topology, frame, e, light.vertices[k]);
    for (int polygonId : topology.edges()[e].polygons) {
      if (mayBeOutline[e]) break;
      const auto& q = frame.polygons[polygonId].vertices;
      for (std::size_t i = 0; i < q.size(); ++i) {
        const ExactPlane3 facePlane(toExact(q[i]), toExact(q[(i + 1) % q.size()]), toExact(q[(i + 2) % q.size()]));
        if (facePlane.is_degenerate()) continue;
        mayBeOutline[e] = planeCutsLight(facePlane, light.exactVertices);
        break;
      }
    }
  }
  return mayBeOutline;
}

void DiscontinuityMesher::Impl::collectVeeFrom(int lightId, const Vec3& v, const std::vector<int>& segments,
                                               int object, const std::vector<bool>& mayBeOutline,
                                               std::set<EeeKey>& eee) {
  const LightFrame& light = lights[lightId];
  const PolygonPlane plane = polygonPlane(light.vertices);
  const Vec3 n = plane.normal;
  const Vec3 u = normalized(cross(n, std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
  const Vec3 w = cross(n, u);
  const double minimumHeight = 1e-9 * scene.size;
  const bool objectMoved = object >= 0 && scope.wants(object);
  struct Image {
    int edge;
    double x0, y0, x1, y1;
  };
  std::vector<Image> images;
  for (int e = 0; e < topology.edgeCount(); ++e) {
    const TopologyEdge& edge = topology.edges()[e];
    if (edge.polygons.empty() || inLightPlane(lightId, edge.polygons)) continue;
    Vec3 a = topology.vertices()[edge.v0].position, b = topology.vertices()[edge.v1].position;
    double ha = dot(n, a - v), hb = dot(n, b - v);
    if (ha <= minimumHeight && hb <= minimumHeight) continue;
    if (ha < minimumHeight) { a = a + (b - a) * ((minimumHeight - ha) / (hb - ha)); ha = minimumHeight; }
    if (hb < minimumHeight) { b = b + (a - b) * ((minimumHeight - hb) / (ha - hb)); hb = minimumHeight; }
    if (!mayBeOutline[e]) continue;
    const Vec3 pa = (a - v) / ha, pb = (b - v) / hb;
    images.push_back({e, dot(pa, u), dot(pa, w), dot(pb, u), dot(pb, w)});
  }
  std::sort(images.begin(), images.end(),
            [](const Image& a, const Image& b) { return std::min(a.x0, a.x1) < std::min(b.x0, b.x1); });
  auto orient = [](double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  };
  for (std::size_t i = 0; i < images.size(); ++i) {
    const Image& a = images[i];
    const double aHi = std::max(a.x0, a.x1);
    const double scale = 1e-9 * (1 + std::fabs(a.x0) + std::fabs(a.y0) + std::fabs(a.x1) + std::fabs(a.y1));
    for (std::size_t j = i + 1; j < images.size() && std::min(images[j].x0, images[j].x1) <= aHi + scale; ++j) {
      const Image& b = images[j];
      if (!objectMoved && !scope.wantsAny({objectOfEdge(a.edge), objectOfEdge(b.edge)})) continue;
      if (std::max(a.y0, a.y1) + scale < std::min(b.y0, b.y1) || std::max(b.y0, b.y1) + scale < std::min(a.y0, a.y1))
        continue;
      const double o1 = orient(a.x0, a.y0, a.x1, a.y1, b.x0, b.y0), o2 = orient(a.x0, a.y0, a.x1, a.y1, b.x1, b.y1);
      const double o3 = orient(b.x0, b.y0, b.x1, b.y1, a.x0, a.y0), o4 = orient(b.x0, b.y0, b.x1, b.y1, a.x1, a.y1);
      const double margin = scale * scale + 1e-12;
      if ((o1 > margin && o2 > margin) || (o1 < -margin && o2 < -margin)) continue;
      if ((o3 > margin && o4 > margin) || (o3 < -margin && o4 < -margin)) continue;
      if (meetAtAnEnd(a.edge, b.edge)) continue;  // an EV event, not EEE (castEeeSurfaces)
      for (int segment : segments) eee.insert(eeeKey(lightId, segment, a.edge, b.edge));
    }
  }
}

bool DiscontinuityMesher::Impl::meetAtAnEnd(int e1, int e2) const {
  const TopologyEdge &a = topology.edges()[e1], &b = topology.edges()[e2];
  if (a.v0 == b.v0 || a.v0 == b.v1 || a.v1 == b.v0 || a.v1 == b.v1) return true;
  auto at = [&](int v) { return toFiltered(topology.vertices()[v].position); };
  const FilteredKernel::Segment_3 sa(at(a.v0), at(a.v1)), sb(at(b.v0), at(b.v1));
  return sb.has_on(at(a.v0)) || sb.has_on(at(a.v1)) || sa.has_on(at(b.v0)) || sa.has_on(at(b.v1));
}

bool DiscontinuityMesher::Impl::sharesVertex(int e1, int e2) const {
  const TopologyEdge &a = topology.edges()[e1], &b = topology.edges()[e2];
  return a.v0 == b.v0 || a.v0 == b.v1 || a.v1 == b.v0 || a.v1 == b.v1;
}

bool DiscontinuityMesher::Impl::parallelPencilEdges(int e1, int e2) const {
  const TopologyEdge &a = topology.edges()[e1], &b = topology.edges()[e2];
  auto position = [&](int v) { return toExact(topology.vertices()[v].position); };
  const ExactPoint3 a1 = position(a.v0), b1 = position(a.v1), a2 = position(b.v0), b2 = position(b.v1);
  if (CGAL::cross_product(b1 - a1, b2 - a2) != CGAL::NULL_VECTOR || CGAL::collinear(a1, b1, a2)) return false;
  for (int polygonId : a.polygons)
    if (std::count(b.polygons.begin(), b.polygons.end(), polygonId)) return false;
  return true;
}

std::vector<ExactFT> DiscontinuityMesher::Impl::eeeBreaks(const ExactPoint3& l0, const ExactPoint3& l1, int e1, int e2) const {
  std::vector<ExactFT> ts;
  auto crossing = [&](const ExactPlane3& plane) {
    if (plane.is_degenerate()) return;
    const ExactFT f0 = plane.a() * l0.x() + plane.b() * l0.y() + plane.c() * l0.z() + plane.d();
    const ExactFT f1 = plane.a() * l1.x() + plane.b() * l1.y() + plane.c() * l1.z() + plane.d();
    if (CGAL::sign(f0) * CGAL::sign(f1) == CGAL::NEGATIVE) ts.push_back(f0 / (f0 - f1));
  };
  const TopologyEdge &a = topology.edges()[e1], &b = topology.edges()[e2];
  auto position = [&](int v) { return toExact(topology.vertices()[v].position); };
  for (int v : {a.v0, a.v1}) crossing(ExactPlane3(position(v), position(b.v0), position(b.v1)));
  for (int v : {b.v0, b.v1}) crossing(ExactPlane3(position(v), position(a.v0), position(a.v1)));
  for (int e : {e1, e2})
    for (int polygonId : topology.edges()[e].polygons) {
      const auto& q = frame.polygons[polygonId].vertices;
      for (std::size_t i = 0; i + 2 < q.size() + 2 && i < q.size(); ++i) {
        const ExactPlane3 plane(toExact(q[i]), toExact(q[(i + 1) % q.size()]), toExact(q[(i + 2) % q.size()]));
        if (!plane.is_degenerate()) { crossing(plane); break; }
      }
    }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

std::vector<ExactFT> DiscontinuityMesher::Impl::eeePierceBreaks(const ExactPoint3& l0, const ExactPoint3& l1, int e1,
                                                                int e2) const {
  std::vector<ExactFT> ts;
  auto position = [&](int v) { return toExact(topology.vertices()[v].position); };
  for (const auto& [e, other] : {std::make_pair(e1, e2), std::make_pair(e2, e1)}) {
    const TopologyEdge& edge = topology.edges()[e];
    const TopologyEdge& o = topology.edges()[other];
    const ExactPoint3 a = position(edge.v0), b = position(edge.v1), oa = position(o.v0), ob = position(o.v1);
    Box3 box;
    box.add(topology.vertices()[edge.v0].position);
    box.add(topology.vertices()[edge.v1].position);
    for (int polygonId : grid.polygonsNear(grid.voxelsOfBox(box))) {
      if (!frame.polygons[polygonId].bounds.overlaps(box)) continue;
      bool adjacent = false;  // a face at the edge's corners meets it there, it does not pierce it
      for (int i = 0; i < topology.polygonSize(polygonId) && !adjacent; ++i) {
        const int v = topology.polygonVertex(polygonId, i);
        adjacent = v == edge.v0 || v == edge.v1;
      }
      if (adjacent) continue;
      for (const ExactTriangle& t : triangles[polygonId]) {
        const CGAL::Orientation sa = CGAL::orientation(t.a, t.b, t.c, a), sb = CGAL::orientation(t.a, t.b, t.c, b);
        if (sa == CGAL::COPLANAR || sb == CGAL::COPLANAR || sa == sb) continue;  // only a crossing pierces
        const ExactAffine f = affineOf(ExactPlane3(t.a, t.b, t.c));
        const ExactFT fa = f(a), fb = f(b);
        const ExactPoint3 p = lerp(a, b, fa / (fa - fb));
        if (!ExactKernel::Triangle_3(t.a, t.b, t.c).has_on(p)) continue;
        const ExactPlane3 plane(p, oa, ob);  // the lines through p meeting the other edge
        if (plane.is_degenerate()) continue;
        const ExactFT f0 = plane.a() * l0.x() + plane.b() * l0.y() + plane.c() * l0.z() + plane.d();
        const ExactFT f1 = plane.a() * l1.x() + plane.b() * l1.y() + plane.c() * l1.z() + plane.d();
        if (CGAL::sign(f0) * CGAL::sign(f1) == CGAL::NEGATIVE) ts.push_back(f0 / (f0 - f1));
      }
    }
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

std::pair<EeeFamily, std::vector<std::pair<ExactFT, ExactFT>>> DiscontinuityMesher::Impl::eeeIntervals(
    const EeeKey& key) const {
  const int lightId = key[0], e1 = key[2], e2 = key[3];
  const LightFrame& light = lights[lightId];
  const auto segment = lightSegment(lightId, key[1]);
  if (!segment) return {};
  const auto& [l0, l1] = *segment;
  const TopologyEdge &edge1 = topology.edges()[e1], &edge2 = topology.edges()[e2];
  EeeFamily family{l0, l1, toExact(topology.vertices()[edge1.v0].position),
                   toExact(topology.vertices()[edge1.v1].position), toExact(topology.vertices()[edge2.v0].position),
                   toExact(topology.vertices()[edge2.v1].position)};
  std::vector<ExactFT> ts = eeeBreaks(l0, l1, e1, e2);
  // Where the line passes a point at which E1 or E2 pierces another polygon
  // (interpenetration), what it meets beyond can change at once: the
  // intervals end there, so that the polyline ends exactly on that line.
  const std::vector<ExactFT> pierced = eeePierceBreaks(l0, l1, e1, e2);
  ts.insert(ts.end(), pierced.begin(), pierced.end());
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  ts.insert(ts.begin(), ExactFT(0));
  ts.push_back(ExactFT(1));
  std::vector<std::pair<ExactFT, ExactFT>> intervals;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const ExactFT mid = (ts[i] + ts[i + 1]) / 2;
    const auto line = eeeLineAt(family, light.chart.plane(), mid);
    if (!line || !eeeLineValid(*line)) continue;
    const ExactPoint3 eye = lerp(l0, l1, mid);
    if (!planeTangentAtEdge(topology, frame, e1, eye) || !planeTangentAtEdge(topology, frame, e2, eye)) continue;
    if (!intervals.empty() && intervals.back().second == ts[i] &&
        !std::binary_search(pierced.begin(), pierced.end(), ts[i]))
      intervals.back().second = ts[i + 1];
    else intervals.emplace_back(ts[i], ts[i + 1]);
  }
  return {std::move(family), std::move(intervals)};
}

EeeCastOptions DiscontinuityMesher::Impl::eeeCastOptions(int lightId) const {
  EeeCastOptions eeeOptions;
  eeeOptions.chordTolerance = kEeeChordTolerance * scene.size;
  eeeOptions.bounds = grid.bounds();
  eeeOptions.roundCurvedVertices = options.roundCurvedEeeVertices;
  if (lightId >= 0) eeeOptions.nearLight = &lights[lightId].polygonNearLight;
  return eeeOptions;
}

std::optional<DiscontinuityMesher::Impl::EeeCast> DiscontinuityMesher::Impl::castEeeFamily(
    const EeeKey& key, const EeeRunSelection& castRun) {
  const int lightId = key[0], e1 = key[2], e2 = key[3];
  const LightFrame& light = lights[lightId];
  if (!castsFor(lightId) || options.boundariesOnly) return std::nullopt;
  const auto segment = lightSegment(lightId, key[1]);
  if (!segment) return std::nullopt;
  const ExactPoint3 l0 = segment->first, l1 = segment->second;
  if (silentFeature(lightId, topology.edges()[e1].polygons) || silentFeature(lightId, topology.edges()[e2].polygons)) {
    ++stats.skips.featuresOfSilentPolygons;
    return std::nullopt;
  }
  ++stats.skips.eeeKeysConsidered;
  auto [family, intervals] = eeeIntervals(key);
  if (intervals.empty()) return std::nullopt;
  ++stats.skips.eeeKeysWithLine;
  // Blockers: the box of the light segment, both edges and the lines beyond.
  std::vector<Vec3> lightEnds{toVec3(l0), toVec3(l1)};
  std::vector<Vec3> ends{toVec3(family.a1), toVec3(family.b1), toVec3(family.a2), toVec3(family.b2)};
  Box3 region = linesBeyondBox(lightEnds, ends, reach, !allInFront(lightId, ends));
  for (const Vec3& p : lightEnds) region.add(p);
  EeeCast result;
  result.voxels = grid.voxelsOfBox(region);
  std::vector<const ExactTriangle*> blockers;
  // The generators' own faces only touch the lines (they are outline edges
  // over these intervals); a convex face cannot reach the line elsewhere.
  auto adjacentConvex = [&](int polygonId) {
    for (int e : {e1, e2})
      for (int face : topology.edges()[e].polygons)
        if (face == polygonId && polygonConvex[polygonId]) return true;
    return false;
  };
  for (int polygonId : grid.polygonsNear(result.voxels)) {
    if (light.polygonInPlane[polygonId] || adjacentConvex(polygonId)) continue;
    for (const ExactTriangle& t : triangles[polygonId]) blockers.push_back(&t);
  }
  ++stats.surfacesCast;
  result.pieces = castEee(family, light.chart.plane(), intervals, blockers, eeeCastOptions(lightId), &result.lineEnds,
                          {}, castRun, &result.pieceRuns, hidingExemption());
  result.planar = eeeFamilyIsPlanar(family);
  result.intervals = std::move(intervals);
  return result;
}

bool DiscontinuityMesher::Impl::castParallelEeeFamily(const EeeKey& key) {
  const int lightId = key[0], e1 = key[2], e2 = key[3];
  auto position = [&](int v) { return toExact(topology.vertices()[v].position); };
  const TopologyEdge &edge1 = topology.edges()[e1], &edge2 = topology.edges()[e2];
  ExactPoint3 a1 = position(edge1.v0), b1 = position(edge1.v1), a2 = position(edge2.v0), b2 = position(edge2.v1);
  if (CGAL::cross_product(b1 - a1, b2 - a2) != CGAL::NULL_VECTOR) return false;  // a ruled family (castEeeFamily)
  // Parallel edges: every line meeting both lies in their plane, so the lines
  // from the light segment meeting both come from the one point where the
  // segment crosses that plane: a pencil there, over the part of the farther
  // edge whose lines from it cross the nearer one. (Edges of one face: the
  // face-plane events; collinear edges, or the segment in the plane or off
  // it: no family.)
  if (!castsFor(lightId) || options.boundariesOnly || CGAL::collinear(a1, b1, a2)) return true;
  for (int polygonId : edge1.polygons)
    if (std::count(edge2.polygons.begin(), edge2.polygons.end(), polygonId)) return true;
  if (silentFeature(lightId, edge1.polygons) || silentFeature(lightId, edge2.polygons)) return true;
  const auto segment = lightSegment(lightId, key[1]);
  if (!segment) return true;
  const ExactAffine plane = affineOf(ExactPlane3(a1, b1, a2));
  const ExactFT s0 = plane(segment->first), s1 = plane(segment->second);
  if (CGAL::sign(s0) * CGAL::sign(s1) != CGAL::NEGATIVE) return true;  // an end in it: that point's own events
  const ExactPoint3 apex = lerp(segment->first, segment->second, s0 / (s0 - s1));
  // t: where the line from the apex through a point of edge 2 meets edge 1's
  // line, as a fraction of the way (the same for every point: parallel).
  const ExactVector3 d = b1 - a1;
  const ExactVector3 across = CGAL::cross_product(a2 - apex, d);
  const ExactFT t = -(CGAL::cross_product(apex - a1, d) * across) / (across * across);
  if (CGAL::sign(t) != CGAL::POSITIVE || t == 1) return true;  // the apex between them, or both on one line from it
  if (t > 1) {  // edge 1 is the farther
    std::swap(a1, a2);
    std::swap(b1, b2);
  }
  const ExactFT lambda = t > 1 ? 1 / t : t;  // near point = apex + lambda (far point − apex)
  // The far edge's part whose lines cross the near edge: the near edge's ends
  // seen from the apex, on the far edge's line, as parameters along it.
  const ExactVector3 farDirection = b2 - a2;
  auto alongFar = [&](const ExactPoint3& nearPoint) {
    const ExactPoint3 x = apex + (nearPoint - apex) / lambda;
    return ((x - a2) * farDirection) / (farDirection * farDirection);
  };
  ExactFT u0 = alongFar(a1), u1 = alongFar(b1);
  if (u1 < u0) std::swap(u0, u1);
  u0 = std::max(u0, ExactFT(0));
  u1 = std::min(u1, ExactFT(1));
  if (!(u0 < u1)) return true;
  ExactPoint3 from = lerp(a2, b2, u0), to = lerp(a2, b2, u1);
  const ExactFT ff = lights[lightId].chart.plane()(from), ft = lights[lightId].chart.plane()(to);
  if (CGAL::sign(ff) != CGAL::POSITIVE && CGAL::sign(ft) != CGAL::POSITIVE) return true;
  clipToFront(from, to, ff, ft);
  if (!planeTangentAtEdge(topology, frame, e1, apex) || !planeTangentAtEdge(topology, frame, e2, apex)) return true;
  DiscontinuitySurface surface;
  surface.type = EventType::EeeLightEdge;
  surface.lightId = lightId;
  surface.generators = eeeGenerators(key);
  Pencil pencil;
  pencil.apex = apex;
  pencil.from = from;
  pencil.to = to;
  pencil.light = Pencil::Light::AtApex;
  ++stats.skips.eeeKeysConsidered;
  cast(std::move(surface), pencil, {PencilSpan::Kind::Beyond, toVec3(apex), toVec3(from), toVec3(to)});
  return true;
}

void DiscontinuityMesher::Impl::castEeeSurfaces(int lightId, const std::set<EeeKey>& eee) {
  std::size_t done = 0;
  for (const EeeKey& key : eee) {
    if (++done % 64 == 0) castingProgress(lightId, 3 + 2.5 * static_cast<double>(done) / static_cast<double>(eee.size()));
    if (key[0] != lightId) continue;
    // Edges meeting where one of them ends (adjacent edges, or edges of
    // objects touching there): a line from the light segment meeting both
    // passes through that point, so the family is the EV surface of that
    // vertex (cast from its own object), and every line of it would hit the
    // faces around the point exactly there, each test exact. (Edges crossing
    // inside both are kept: no vertex's EV surface holds those lines.)
    if (meetAtAnEnd(key[2], key[3])) continue;
    if (castParallelEeeFamily(key)) continue;
    auto cast = castEeeFamily(key);
    if (!cast) continue;
    collectEeeeTriples(key, *cast, false);
    DiscontinuitySurface surface;
    surface.type = EventType::EeeLightEdge;
    surface.lightId = lightId;
    surface.generators = eeeGenerators(key);
    surface.pieces = std::move(cast->pieces);
    surface.pieceRuns = std::move(cast->pieceRuns);
    surface.straightTrace = cast->planar;
    PencilFrontier frontier;
    frontier.everywhere = cast->lineEnds.unbounded;
    frontier.darkEnds = std::move(cast->lineEnds.darkEnds);
    registerSurface(std::move(surface), cast->voxels, std::nullopt, std::move(frontier));
  }
}

bool DiscontinuityMesher::Impl::exactlyPlanarConvex(const std::vector<ExactPoint3>& q) {
  const std::size_t n = q.size();
  if (n < 3 || CGAL::collinear(q[0], q[1], q[2])) return false;
  for (std::size_t i = 3; i < n; ++i)
    if (CGAL::orientation(q[0], q[1], q[2], q[i]) != CGAL::COPLANAR) return false;
  const PlaneChart chart(affineOf(ExactPlane3(q[0], q[1], q[2])));
  CGAL::Orientation turn = CGAL::COLLINEAR;
  for (std::size_t i = 0; i < n; ++i) {
    const CGAL::Orientation o = CGAL::orientation(chart.toChart(q[i]), chart.toChart(q[(i + 1) % n]),
                                                  chart.toChart(q[(i + 2) % n]));
    if (o == CGAL::COLLINEAR) continue;
    if (turn != CGAL::COLLINEAR && o != turn) return false;
    turn = o;
  }
  return turn != CGAL::COLLINEAR;
}

void DiscontinuityMesher::Impl::castFacePlaneSurfaces(int lightId) {
  if (!castsFor(lightId) || options.boundariesOnly) return;
  const LightFrame& light = lights[lightId];
  for (const ScenePolygon& polygon : frame.polygons) {
    if (light.polygonInPlane[polygon.id]) continue;
    if (!analysis.casts(lightId, polygon.id)) {
      ++stats.skips.featuresOfSilentPolygons;
      continue;
    }
    // The face, or for a convex polygon whose corners are coplanar only to
    // within rounding, each corner's triangle (previous, corner, next): seen
    // from a point of its plane the corner's two edges line up, which is
    // where the polygon turns edge-on for them.
    std::vector<ExactPoint3> whole;
    std::vector<int> wholeVertex;
    for (int i = 0; i < topology.polygonSize(polygon.id); ++i) {
      whole.push_back(toExact(polygon.vertices[i]));
      wholeVertex.push_back(topology.polygonVertex(polygon.id, i));
    }
    std::vector<std::pair<std::vector<ExactPoint3>, std::vector<int>>> candidates;
    if (exactlyPlanarConvex(whole)) {
      candidates.emplace_back(whole, wholeVertex);
    } else if (polygonConvex[polygon.id]) {
      candidates = cornerTriangles(whole, wholeVertex);
    }
    PlaneFace owner{polygon.objectIndex, polygon.id, {}};
    for (int i = 0; i < topology.polygonSize(polygon.id); ++i) owner.edges.push_back(topology.polygonEdge(polygon.id, i));
    for (const auto& [candidateFace, candidateVertex] : candidates) castFacePlane(lightId, owner, candidateFace, candidateVertex);
  }
  for (const OpenRim& rim : openRims(lightId))
    for (const auto& [face, faceVertices] : rim.faces) castFacePlane(lightId, rim.owner, face, faceVertices);
}

std::vector<std::pair<std::vector<ExactPoint3>, std::vector<int>>> DiscontinuityMesher::Impl::cornerTriangles(
    const std::vector<ExactPoint3>& corners, const std::vector<int>& vertices) {
  std::vector<std::pair<std::vector<ExactPoint3>, std::vector<int>>> triangles;
  const std::size_t m = corners.size();
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t h = (i + m - 1) % m, j = (i + 1) % m;
    if (CGAL::collinear(corners[h], corners[i], corners[j])) continue;
    triangles.push_back({{corners[h], corners[i], corners[j]}, {vertices[h], vertices[i], vertices[j]}});
  }
  return triangles;
}

std::vector<DiscontinuityMesher::Impl::OpenRim> DiscontinuityMesher::Impl::openRims(int lightId) const {
  // Boundary edges (of one polygon) joined end to end into closed loops; a
  // vertex with more than two boundary edges makes its loops ambiguous.
  std::vector<int> boundaryAt(static_cast<std::size_t>(topology.vertexCount()), 0);
  for (int e = 0; e < topology.edgeCount(); ++e) {
    const TopologyEdge& edge = topology.edges()[e];
    if (edge.polygons.size() != 1) continue;
    ++boundaryAt[static_cast<std::size_t>(edge.v0)];
    ++boundaryAt[static_cast<std::size_t>(edge.v1)];
  }
  std::vector<char> walked(static_cast<std::size_t>(topology.edgeCount()), 0);
  std::vector<OpenRim> rims;
  for (int first = 0; first < topology.edgeCount(); ++first) {
    const TopologyEdge& start = topology.edges()[first];
    if (walked[first] || start.polygons.size() != 1) continue;
    OpenRim rim;
    rim.owner.object = start.object;
    bool closed = false, simple = true;
    int edge = first, at = start.v1;
    std::vector<int> vertices{start.v0};
    while (true) {
      walked[edge] = 1;
      rim.owner.edges.push_back(edge);
      simple = simple && boundaryAt[static_cast<std::size_t>(at)] == 2;
      if (at == start.v0) {
        closed = true;
        break;
      }
      vertices.push_back(at);
      int next = -1;
      for (int e : topology.vertices()[at].edges)
        if (e != edge && !walked[e] && topology.edges()[e].polygons.size() == 1) next = e;
      if (next < 0 || !simple) break;
      const TopologyEdge& n = topology.edges()[next];
      at = n.v0 == at ? n.v1 : n.v0;
      edge = next;
    }
    if (!closed || !simple || vertices.size() < 3) continue;
    // One polygon's own outline (a lone polygon): its face-plane events.
    std::set<int> polygons;
    for (int e : rim.owner.edges) polygons.insert(topology.edges()[e].polygons.front());
    if (polygons.size() < 2) continue;
    // As for a polygon (castFacePlaneSurfaces): the rim whole when it is
    // exactly planar and convex, each corner's triangle when it is convex
    // and planar only to within rounding (1e-9 of the scene's size: a turned
    // rim's corners round off its plane), else nothing.
    ScenePolygon loop;
    std::vector<ExactPoint3> corners;
    for (int v : vertices) {
      loop.vertices.push_back(topology.vertices()[v].position);
      corners.push_back(toExact(loop.vertices.back()));
    }
    const PolygonPlane fit = polygonPlane(loop.vertices);
    loop.normal = fit.normal;
    const bool exact = exactlyPlanarConvex(corners);
    double offPlane = 0.0;
    for (const Vec3& v : loop.vertices) offPlane = std::fmax(offPlane, std::fabs(dot(fit.normal, v - fit.centroid)));
    if (!exact && !(isConvex(loop) && offPlane <= 1e-9 * scene.size)) continue;
    // A rim in the plane of a polygon along it bounds a flat patch whose
    // polygons' planes are cast already.
    bool flat = false;
    for (int polygonId : polygons) {
      bool inPlane = true;
      for (const Vec3& v : frame.polygons[polygonId].vertices)
        inPlane = inPlane && (exact ? ExactPlane3(corners[0], corners[1], corners[2]).has_on(toExact(v))
                                    : std::fabs(dot(fit.normal, v - fit.centroid)) <= 1e-9 * scene.size);
      flat = flat || inPlane;
    }
    if (flat) continue;
    if (exact) {
      rim.faces.emplace_back(corners, vertices);
    } else {
      rim.faces = cornerTriangles(corners, vertices);
    }
    // The rim's events cast for the light when some polygon along it casts.
    bool casts = false;
    for (int polygonId : polygons) casts = casts || (analysis.casts(lightId, polygonId) && !lights[lightId].polygonInPlane[polygonId]);
    if (!casts) continue;
    rims.push_back(std::move(rim));
  }
  return rims;
}

void DiscontinuityMesher::Impl::castFacePlane(int lightId, const PlaneFace& owner,
                                             const std::vector<ExactPoint3>& candidateFace,
                                             const std::vector<int>& candidateVertex) {
  const LightFrame& light = lights[lightId];
  const int n = static_cast<int>(light.vertices.size());
  // An update casts a static face's events only where a moved edge crosses its plane.
  const bool faceMoved = scope.wants(owner.object);
  std::vector<ExactPoint3> face = candidateFace;
  const ExactPlane3 plane(face[0], face[1], face[2]);
  const ExactAffine f = affineOf(plane);
  std::vector<ExactFT> side;
  for (const ExactPoint3& v : light.exactVertices) side.push_back(f(v));
  bool anyPositive = false, anyNegative = false;
  for (const ExactFT& value : side) {
    anyPositive = anyPositive || CGAL::sign(value) == CGAL::POSITIVE;
    anyNegative = anyNegative || CGAL::sign(value) == CGAL::NEGATIVE;
  }
  bool anyZero = false;
  for (const ExactFT& value : side) anyZero = anyZero || CGAL::sign(value) == CGAL::ZERO;
  if (!anyZero && (!anyPositive || !anyNegative)) return;  // the plane misses the light
  // Only the face's part in front of the light sees it edge-on: the face
  // clipped to the light's closed front side (it may touch the light's
  // plane along an edge or at a vertex, even a light vertex, or cross it,
  // holding part of the light's chord). `faceVertex`: the topology vertex
  // of each corner, -1 for a corner made by the clipping.
  std::vector<int> faceVertex = candidateVertex;
  {
    const ExactAffine& g = light.chart.plane();
    std::vector<ExactPoint3> clipped;
    std::vector<int> clippedVertex;
    bool front = false;
    for (std::size_t i = 0; i < face.size(); ++i) {
      const std::size_t j = (i + 1) % face.size();
      const ExactFT gi = g(face[i]), gj = g(face[j]);
      const CGAL::Sign si = CGAL::sign(gi), sj = CGAL::sign(gj);
      front = front || si == CGAL::POSITIVE;
      if (si != CGAL::NEGATIVE) {
        clipped.push_back(face[i]);
        clippedVertex.push_back(faceVertex[i]);
      }
      if (si * sj == CGAL::NEGATIVE) {
        clipped.push_back(lerp(face[i], face[j], gi / (gi - gj)));
        clippedVertex.push_back(-1);
      }
    }
    if (!front) return;
    face = std::move(clipped);
    faceVertex = std::move(clippedVertex);
  }
  std::vector<ExactPoint3> chordEnds;  // where the face's plane meets the light's boundary
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    const CGAL::Sign s0 = CGAL::sign(side[k]), s1 = CGAL::sign(side[k1]);
    ExactPoint3 apex;
    DiscontinuitySurface surface;
    surface.lightId = lightId;
    if (s0 == CGAL::ZERO) {  // a light vertex in the face's plane
      apex = light.exactVertices[k];
      surface.type = EventType::EvLightVertex;
      surface.generators.lightVertex = k;
    } else if (s0 * s1 == CGAL::NEGATIVE) {
      apex = lerp(light.exactVertices[k], light.exactVertices[k1], side[k] / (side[k] - side[k1]));
      surface.type = EventType::EeeLightEdge;
      surface.generators.lightEdge = k;
    } else {
      continue;
    }
    surface.generators.edges = owner.edges;
    // The face's extreme vertices as seen from the apex bound the pencil.
    // The apex may lie on the face (a face touching the light's plane): at
    // a vertex (a light vertex on it), or inside an edge, where the face
    // spans half the plane around it: two pencils, split at a vertex off
    // that edge.
    const PlaneChart chart(f);
    const ExactPoint2 o = chart.toChart(apex);
    chordEnds.push_back(apex);
    std::vector<std::pair<std::size_t, std::size_t>> fans;
    for (std::size_t i = 0; i < face.size() && fans.empty(); ++i) {
      const std::size_t j = (i + 1) % face.size();
      if (face[i] == apex || face[j] == apex || !CGAL::collinear(face[i], face[j], apex) ||
          !CGAL::collinear_are_strictly_ordered_along_line(face[i], apex, face[j]))
        continue;
      std::size_t w = (j + 1) % face.size();
      while (CGAL::collinear(face[i], face[j], face[w])) w = (w + 1) % face.size();
      fans = {{i, w}, {w, j}};
    }
    if (fans.empty()) {
      std::size_t right = face[0] == apex ? 1 : 0, left = right;
      for (std::size_t i = right + 1; i < face.size(); ++i) {
        if (face[i] == apex) continue;
        if (CGAL::orientation(o, chart.toChart(face[right]), chart.toChart(face[i])) == CGAL::RIGHT_TURN) right = i;
        if (CGAL::orientation(o, chart.toChart(face[left]), chart.toChart(face[i])) == CGAL::LEFT_TURN) left = i;
      }
      if (right == left) continue;
      fans = {{right, left}};
    }
    for (const auto& [right, left] : fans) {
      if (!faceMoved) break;
      Pencil pencil;
      pencil.apex = apex;
      pencil.from = face[right];
      pencil.to = face[left];
      pencil.light = Pencil::Light::AtApex;
      pencil.inPlaneFace = face;
      const Vec3 a = toVec3(apex), from = toVec3(face[right]), to = toVec3(face[left]);
      cast(surface, pencil, {PencilSpan::Kind::Beyond, a, from, to}, owner.polygonId);
    }
  }
  // The lines from the light's chord in this plane through the face fill
  // the event between the two pencils above: a pencil through each vertex
  // of the face, over the chord.
  if (chordEnds.size() < 2 || chordEnds.front() == chordEnds.back()) return;
  castFacePlaneCrossings(lightId, owner, face, chordEnds.front(), chordEnds.back(), f, faceMoved);
  for (std::size_t i = 0; i < face.size() && faceMoved; ++i) {
    // A vertex on the chord's line (a face touching the light's plane
    // there) has no pencil: its lines stay in the light's plane.
    // (So is every corner the clipping made.)
    if (faceVertex[i] < 0 || CGAL::collinear(face[i], chordEnds.front(), chordEnds.back())) continue;
    DiscontinuitySurface surface;
    surface.lightId = lightId;
    surface.type = EventType::EeeLightEdge;
    surface.generators.edges = owner.edges;
    surface.generators.vertices = {faceVertex[i]};
    Pencil pencil;
    pencil.apex = face[i];
    pencil.from = chordEnds.front();
    pencil.to = chordEnds.back();
    pencil.light = Pencil::Light::AtParameter;
    const Vec3 p = toVec3(face[i]), v0 = toVec3(pencil.from), v1 = toVec3(pencil.to);
    cast(std::move(surface), pencil, {PencilSpan::Kind::Behind, p, v0, v1}, owner.polygonId);
  }
}

void DiscontinuityMesher::Impl::castFacePlaneCrossings(int lightId, const PlaneFace& owner,
                                                      const std::vector<ExactPoint3>& face, const ExactPoint3& chordFrom,
                                                      const ExactPoint3& chordTo, const ExactAffine& plane,
                                                      bool faceMoved) {
  // An edge E of another feature crossing the face's plane at Q: the lines
  // of this plane from the light's chord through Q that meet the face meet
  // the light's boundary, the face's outline (edge-on from the chord) and E:
  // EEE lines, all through Q. Seen from a point of the plane the chord's and
  // the face's images lie on one line, which E's image crosses: the region
  // vertex where the light edge meets E's image changes there. A pencil at Q
  // over the part of the chord whose lines from Q meet the face (split where
  // E stops being an outline edge seen from the chord).
  const LightFrame& light = lights[lightId];
  const PlaneChart chart(plane);
  std::vector<Vec3> facePoints;
  std::vector<ExactPoint2> face2;
  for (const ExactPoint3& q : face) {
    facePoints.push_back(toVec3(q));
    face2.push_back(chart.toChart(q));
  }
  Box3 region = linesBeyondBox({toVec3(chordFrom), toVec3(chordTo)}, facePoints, reach, false);
  region.add(toVec3(chordFrom));
  region.add(toVec3(chordTo));
  // The face's turn (the clipping can leave collinear corners).
  CGAL::Orientation turn = CGAL::COLLINEAR;
  for (std::size_t i = 0; i < face2.size() && turn == CGAL::COLLINEAR; ++i)
    turn = CGAL::orientation(face2[i], face2[(i + 1) % face2.size()], face2[(i + 2) % face2.size()]);
  if (turn == CGAL::COLLINEAR) return;
  const ExactPoint2 c0 = chart.toChart(chordFrom), c1 = chart.toChart(chordTo);
  const ExactKernel::Vector_2 along = c1 - c0;
  auto cross2 = [](const ExactKernel::Vector_2& u, const ExactKernel::Vector_2& v) { return u.x() * v.y() - u.y() * v.x(); };
  // The plane in intervals: most edges nearby lie wholly on one side of it,
  // which intervals certify without building exact values.
  const CGAL::Interval_nt<> pa(CGAL::to_interval(plane.a)), pb(CGAL::to_interval(plane.b)),
      pc(CGAL::to_interval(plane.c)), pd(CGAL::to_interval(plane.d));
  auto sideInterval = [&](const Vec3& v) { return pa * v.x + pb * v.y + pc * v.z + pd; };
  for (int e : edgesNear(grid.voxelsOfBox(region))) {
    const TopologyEdge& edge = topology.edges()[e];
    if (!faceMoved && !scope.wants(edge.object)) continue;
    if (edge.polygons.empty() || inLightPlane(lightId, edge.polygons)) continue;
    const CGAL::Interval_nt<> ip = sideInterval(topology.vertices()[edge.v0].position),
                              iq = sideInterval(topology.vertices()[edge.v1].position);
    if ((ip.inf() > 0 && iq.inf() > 0) || (ip.sup() < 0 && iq.sup() < 0)) continue;  // no crossing (certain)
    const ExactPoint3 p = toExact(topology.vertices()[edge.v0].position);
    const ExactPoint3 q = toExact(topology.vertices()[edge.v1].position);
    const ExactFT fp = plane(p), fq = plane(q);
    if (CGAL::sign(fp) * CGAL::sign(fq) != CGAL::NEGATIVE) continue;  // an end in the plane: a corner's own events
    const ExactPoint3 crossing = lerp(p, q, fp / (fp - fq));
    if (CGAL::sign(light.chart.plane()(crossing)) != CGAL::POSITIVE) continue;
    const ExactPoint2 o = chart.toChart(crossing);
    // Q on the face or its outline (E pierces or touches it): not this event.
    bool outside = false;
    for (std::size_t i = 0; i < face2.size() && !outside; ++i)
      outside = CGAL::orientation(face2[i], face2[(i + 1) % face2.size()], o) != turn;
    if (!outside || CGAL::collinear(c0, c1, o)) continue;
    // The face's extreme corners seen from Q bound the lines from Q that meet it.
    std::size_t right = 0, left = 0;
    for (std::size_t i = 1; i < face2.size(); ++i) {
      if (CGAL::orientation(o, face2[right], face2[i]) == CGAL::RIGHT_TURN) right = i;
      if (CGAL::orientation(o, face2[left], face2[i]) == CGAL::LEFT_TURN) left = i;
    }
    if (right == left) continue;
    const ExactKernel::Vector_2 toRight = face2[right] - o, toLeft = face2[left] - o;
    auto meetsFace = [&](const ExactFT& t) {  // the line from Q through the chord's point t
      const ExactKernel::Vector_2 w = (c0 - o) + along * t;
      const ExactKernel::Vector_2 back = -w;
      for (const ExactKernel::Vector_2& d : {w, back})
        if (CGAL::sign(cross2(toRight, d)) != CGAL::NEGATIVE && CGAL::sign(cross2(d, toLeft)) != CGAL::NEGATIVE)
          return true;
      return false;
    };
    // Breaks: where the wedge's sides and E's faces' planes meet the chord.
    std::vector<ExactFT> ts{ExactFT(0), ExactFT(1)};
    for (const ExactKernel::Vector_2& side : {toRight, toLeft}) {
      const ExactFT denominator = cross2(side, along);
      if (CGAL::sign(denominator) == CGAL::ZERO) continue;
      const ExactFT t = -cross2(side, c0 - o) / denominator;
      if (CGAL::sign(t) == CGAL::POSITIVE && t < 1) ts.push_back(t);
    }
    for (int polygonId : edge.polygons) {
      const auto& v = frame.polygons[polygonId].vertices;
      const ExactPlane3 facePlane(toExact(v[0]), toExact(v[1]), toExact(v[2]));
      if (facePlane.is_degenerate()) continue;
      const ExactAffine g = affineOf(facePlane);
      const ExactFT g0 = g(chordFrom), g1 = g(chordTo);
      if (CGAL::sign(g0) * CGAL::sign(g1) == CGAL::NEGATIVE) ts.push_back(g0 / (g0 - g1));
    }
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    std::vector<std::pair<ExactFT, ExactFT>> runs;
    for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
      const ExactFT mid = (ts[i] + ts[i + 1]) / 2;
      if (!meetsFace(mid) || !planeTangentAtEdge(topology, frame, e, lerp(chordFrom, chordTo, mid))) continue;
      if (!runs.empty() && runs.back().second == ts[i]) runs.back().second = ts[i + 1];
      else runs.emplace_back(ts[i], ts[i + 1]);
    }
    for (const auto& [t0, t1] : runs) {
      DiscontinuitySurface surface;
      surface.lightId = lightId;
      surface.type = EventType::EeeLightEdge;
      surface.generators.edges = owner.edges;
      surface.generators.edges.push_back(e);
      Pencil pencil;
      pencil.apex = crossing;
      pencil.from = lerp(chordFrom, chordTo, t0);
      pencil.to = lerp(chordFrom, chordTo, t1);
      pencil.light = Pencil::Light::AtParameter;
      const Vec3 apex = toVec3(crossing), v0 = toVec3(pencil.from), v1 = toVec3(pencil.to);
      cast(std::move(surface), pencil, {PencilSpan::Kind::Behind, apex, v0, v1}, owner.polygonId);
    }
  }
}

std::optional<Box3> DiscontinuityMesher::Impl::horizonRegion(int lightId, const ScenePolygon& receiver) const {
  const LightFrame& light = lights[lightId];
  const ExactAffine& f = meshes[receiver.id].chart().plane();
  Box3 region = receiver.bounds;
  bool above = false, below = false;
  const int n = static_cast<int>(light.exactVertices.size());
  for (int k = 0; k < n; ++k) {
    const CGAL::Sign s = CGAL::sign(f(light.exactVertices[k]));
    above = above || s == CGAL::POSITIVE;
    below = below || s == CGAL::NEGATIVE;
    region.add(light.vertices[k]);  // the horizon's ends lie on the light
  }
  if (!above || !below) return std::nullopt;
  return region;
}

namespace {

/// a and b strictly on one side of the line through p and q: the segment
/// ab misses the line. Two filtered orientation tests, where the exact
/// intersection of the line with ab would often build its exact values.
bool strictlyOnOneSide(const ExactPoint2& p, const ExactPoint2& q, const ExactPoint2& a, const ExactPoint2& b) {
  const CGAL::Orientation sa = CGAL::orientation(p, q, a);
  return sa != CGAL::COLLINEAR && CGAL::orientation(p, q, b) == sa;
}

}  // namespace

std::optional<std::array<ExactPoint3, 2>> DiscontinuityMesher::Impl::horizonEnds(int lightId,
                                                                              const ScenePolygon& receiver) const {
  const LightFrame& light = lights[lightId];
  const int n = static_cast<int>(light.exactVertices.size());
  const ExactAffine& f = meshes[receiver.id].chart().plane();
  std::vector<ExactFT> side;
  for (const ExactPoint3& v : light.exactVertices) side.push_back(f(v));
  std::vector<ExactPoint3> ends;
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    if (CGAL::sign(side[k]) == CGAL::ZERO) ends.push_back(light.exactVertices[k]);
    else if (CGAL::sign(side[k]) * CGAL::sign(side[k1]) == CGAL::NEGATIVE)
      ends.push_back(lerp(light.exactVertices[k], light.exactVertices[k1], side[k] / (side[k] - side[k1])));
  }
  if (ends.size() != 2) return std::nullopt;
  return std::array<ExactPoint3, 2>{ends[0], ends[1]};
}

std::vector<DiscontinuitySurface> DiscontinuityMesher::Impl::horizonLines(int lightId, const ScenePolygon& receiver,
                                                                          std::vector<int>& voxels) const {
  voxels.clear();
  const LightFrame& light = lights[lightId];
  const std::optional<Box3> region = horizonRegion(lightId, receiver);
  if (!region) return {};
  const PlaneChart& chart = meshes[receiver.id].chart();
  const ExactAffine& f = chart.plane();
  const std::optional<std::array<ExactPoint3, 2>> ends = horizonEnds(lightId, receiver);
  if (!ends) return {};
  const ExactPoint2 h0 = chart.toChart((*ends)[0]), h1 = chart.toChart((*ends)[1]);
  // Every line that reaches the receiver runs from H to it, in the hull of
  // both: an edge piercing the plane outside it generates none (its lines'
  // pieces would miss the receiver). In doubles, kept where near the hull.
  std::vector<FilteredKernel::Point_2> corners2, hull2;
  for (const ExactPoint2* h : {&h0, &h1}) corners2.emplace_back(CGAL::to_double(h->x()), CGAL::to_double(h->y()));
  for (const ExactPoint2& c : meshes[receiver.id].outline()) corners2.emplace_back(CGAL::to_double(c.x()), CGAL::to_double(c.y()));
  CGAL::convex_hull_2(corners2.begin(), corners2.end(), std::back_inserter(hull2));
  const double hullMargin = 1e-9 * scene.size;
  auto outsideHull = [&](const ExactPoint2& q) {
    if (hull2.size() < 3) return false;
    const double x = CGAL::to_double(q.x()), y = CGAL::to_double(q.y());
    for (std::size_t i = 0; i < hull2.size(); ++i) {
      const auto& a = hull2[i];
      const auto& b = hull2[(i + 1) % hull2.size()];
      const double ex = b.x() - a.x(), ey = b.y() - a.y(), length = std::hypot(ex, ey);
      if (length > 0 && (ex * (y - a.y()) - ey * (x - a.x())) / length < -hullMargin) return true;  // right of a CCW edge
    }
    return false;
  };
  std::vector<HorizonPierce> pierces;
  std::vector<ExactSegment2> traces;
  std::vector<int> tracePolygons;  // whose trace each is
  std::set<int> edgesSeen;
  voxels = grid.voxelsOfBox(*region);
  // (After `voxels`: an update finds the stored lines there and drops them.)
  if (!wantsHorizon(lightId, receiver.id)) return {};
  // The receiver's corners: a face of its object along one of its edges
  // meets its plane only on that edge, and an edge from one of its corners
  // leaves it there; the chart's plane (from doubles) may cut them all the
  // same, a hair off the outline.
  std::vector<int> corners;
  for (int i = 0; i < topology.polygonSize(receiver.id); ++i) corners.push_back(topology.polygonVertex(receiver.id, i));
  std::sort(corners.begin(), corners.end());
  auto isCorner = [&](int v) { return std::binary_search(corners.begin(), corners.end(), v); };
  // Most polygons lie wholly on one side of the plane: the doubles (the
  // input corners) tell, with no exact value built.
  const PlaneSignFilter planeSign(f.a, f.b, f.c, f.d);
  auto oneSide = [&](const Vec3& a, const Vec3& b) {
    const std::optional<CGAL::Sign> s = planeSign.at(a);
    return s && planeSign.at(b) == s;
  };
  for (int polygonId : grid.polygonsNear(voxels)) {
    if (polygonId == receiver.id || light.polygonInPlane[polygonId]) continue;
    int shared = 0;
    for (int i = 0; i < topology.polygonSize(polygonId); ++i) shared += isCorner(topology.polygonVertex(polygonId, i));
    for (const ExactTriangle& t : triangles[polygonId]) {
      if (shared >= 2) break;  // a neighbour along an edge: no trace
      if (oneSide(t.da, t.db) && planeSign.at(t.dc) == planeSign.at(t.da)) continue;
      const ExactFT fa = f(t.a), fb = f(t.b), fc = f(t.c);
      const std::array<const ExactPoint3*, 3> p{&t.a, &t.b, &t.c};
      const std::array<const ExactFT*, 3> v{&fa, &fb, &fc};
      std::vector<ExactPoint2> cut;
      bool pos = false, neg = false;
      for (int i = 0; i < 3; ++i) {
        pos = pos || CGAL::sign(*v[i]) == CGAL::POSITIVE;
        neg = neg || CGAL::sign(*v[i]) == CGAL::NEGATIVE;
      }
      if (!pos || !neg) continue;  // touching only: grazing lines pass
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if (CGAL::sign(*v[i]) == CGAL::ZERO) cut.push_back(chart.toChart(*p[i]));
        if (CGAL::sign(*v[i]) * CGAL::sign(*v[j]) == CGAL::NEGATIVE)
          cut.push_back(chart.toChart(lerp(*p[i], *p[j], *v[i] / (*v[i] - *v[j]))));
      }
      if (cut.size() == 2 && cut[0] != cut[1]) {
        traces.emplace_back(cut[0], cut[1]);
        tracePolygons.push_back(polygonId);
      }
    }
    for (int i = 0; i < topology.polygonSize(polygonId); ++i) {
      const int e = topology.polygonEdge(polygonId, i);
      if (!edgesSeen.insert(e).second) continue;
      if (isCorner(topology.edges()[e].v0) || isCorner(topology.edges()[e].v1)) continue;
      if (oneSide(topology.vertices()[topology.edges()[e].v0].position,
                  topology.vertices()[topology.edges()[e].v1].position))
        continue;
      const ExactPoint3 a = toExact(topology.vertices()[topology.edges()[e].v0].position);
      const ExactPoint3 b = toExact(topology.vertices()[topology.edges()[e].v1].position);
      const ExactFT fa = f(a), fb = f(b);
      if (CGAL::sign(fa) * CGAL::sign(fb) != CGAL::NEGATIVE) continue;
      ExactPoint2 q = chart.toChart(lerp(a, b, fa / (fa - fb)));
      if (!outsideHull(q)) pierces.push_back({std::move(q), e});
    }
  }
  // Candidate critical lines: (apex on H, generators in order).
  struct Candidate {
    ExactPoint2 apex;
    std::vector<int> generators;  // indices into pierces, nearest first
    EventType type;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < pierces.size(); ++i)
    for (const ExactPoint2& h : {h0, h1}) candidates.push_back({h, {static_cast<int>(i)}, EventType::EvLightVertex});
  const ExactSegment2 horizon(h0, h1);
  for (std::size_t i = 0; i < pierces.size(); ++i)
    for (std::size_t j = i + 1; j < pierces.size(); ++j) {
      if (pierces[i].q == pierces[j].q || sharesVertex(pierces[i].edge, pierces[j].edge)) continue;
      if (strictlyOnOneSide(pierces[i].q, pierces[j].q, h0, h1)) continue;
      const auto meeting = CGAL::intersection(ExactKernel::Line_2(pierces[i].q, pierces[j].q), horizon);
      const ExactPoint2* h = meeting ? boost::get<ExactPoint2>(&*meeting) : nullptr;
      if (!h || *h == h0 || *h == h1) continue;
      const bool iFirst = CGAL::has_smaller_distance_to_point(*h, pierces[i].q, pierces[j].q);
      candidates.push_back({*h, iFirst ? std::vector<int>{int(i), int(j)} : std::vector<int>{int(j), int(i)},
                            EventType::EeeLightEdge});
    }
  std::vector<DiscontinuitySurface> lines;
  for (const Candidate& c : candidates)
    if (auto line = horizonLine(lightId, receiver, chart, c.apex, c.generators, c.type, pierces, traces, tracePolygons))
      lines.push_back(std::move(*line));
  return lines;
}

std::optional<DiscontinuitySurface> DiscontinuityMesher::Impl::horizonLine(
    int lightId, const ScenePolygon& receiver, const PlaneChart& chart, const ExactPoint2& apex,
    const std::vector<int>& generators, EventType type, const std::vector<HorizonPierce>& pierces,
    const std::vector<ExactSegment2>& traces, const std::vector<int>& tracePolygons) const {
  const ExactPoint3 eye = chart.lift(apex);
  for (int g : generators)
    if (!planeTangentAtEdge(topology, frame, pierces[g].edge, eye)) return std::nullopt;
  const ExactPoint2& last = pierces[generators.back()].q;
  if (apex == last) return std::nullopt;
  // Positions s along apex + s (last − apex); generators sit at their own s.
  const ExactKernel::Vector_2 d = last - apex;
  auto positionOf = [&](const ExactPoint2& p) { return ((p - apex) * d) / (d * d); };
  std::vector<ExactFT> generatorPositions;
  for (int g : generators) generatorPositions.push_back(positionOf(pierces[g].q));
  const ExactKernel::Line_2 line(apex, last);
  std::optional<ExactFT> end;
  // A polygon along a generator edge traces a line through that generator's
  // point, which meets this line there only (or runs along it: grazing):
  // skipped without proving the two points equal exactly.
  std::vector<int> generatorPolygons;
  for (int g : generators)
    for (int polygonId : topology.edges()[pierces[g].edge].polygons) generatorPolygons.push_back(polygonId);
  for (std::size_t k = 0; k < traces.size(); ++k) {
    if (std::find(generatorPolygons.begin(), generatorPolygons.end(), tracePolygons[k]) != generatorPolygons.end())
      continue;
    const ExactSegment2& trace = traces[k];
    if (strictlyOnOneSide(apex, last, trace.source(), trace.target())) continue;
    const auto meeting = CGAL::intersection(line, trace);
    const ExactPoint2* p = meeting ? boost::get<ExactPoint2>(&*meeting) : nullptr;
    if (!p) continue;  // misses, or runs along the line: grazing
    const ExactFT s = positionOf(*p);
    if (std::find(generatorPositions.begin(), generatorPositions.end(), s) != generatorPositions.end()) continue;
    if (CGAL::sign(s) == CGAL::POSITIVE && s < 1) return std::nullopt;  // blocked between the light and the generators
    if (s > 1 && (!end || s < *end)) end = s;
  }
  // Beyond the last generator up to the first trace, or past the whole
  // receiver (its farthest corner along the line, and four diagonals more):
  // the generators may lie far from a small receiver, and a line stopped
  // short of it left its event out of the mesh.
  double farthest = 1.0;
  const double dx = CGAL::to_double(d.x()), dy = CGAL::to_double(d.y()), dd = dx * dx + dy * dy;
  for (const ExactPoint2& corner : meshes[receiver.id].outline()) {
    const double along = ((CGAL::to_double(corner.x()) - CGAL::to_double(apex.x())) * dx +
                          (CGAL::to_double(corner.y()) - CGAL::to_double(apex.y())) * dy) / dd;
    farthest = std::fmax(farthest, along);
  }
  const ExactFT reachFactor = end ? *end : ExactFT(farthest + 4 * receiver.bounds.diagonal() / std::sqrt(dd));
  const ExactPoint2 stop = apex + d * reachFactor;
  DiscontinuitySurface surface;
  surface.type = type;
  surface.lightId = lightId;
  surface.receiverPlane = receiver.id;
  for (int g : generators) surface.generators.edges.push_back(pierces[g].edge);
  surface.pieces.push_back({receiver.id, chart.lift(last), chart.lift(stop)});
  return surface;
}

void DiscontinuityMesher::Impl::addHorizonEvents(int lightId) {
  std::vector<int> voxels;
  for (const ScenePolygon& receiver : frame.polygons)
    if (horizonRegion(lightId, receiver) && !wantsHorizon(lightId, receiver.id)) ++stats.skips.horizonSearchesSkipped;
  for (const ScenePolygon& receiver : frame.polygons)
    for (DiscontinuitySurface& line : horizonLines(lightId, receiver, voxels))
      registerSurface(std::move(line), voxels, std::nullopt);
}

void DiscontinuityMesher::Impl::addLightPlaneTraces(int lightId) {
  const LightFrame& light = lights[lightId];
  const ExactAffine& f = light.chart.plane();
  for (const ScenePolygon& receiver : frame.polygons) {
    if (!scope.wants(receiver.objectIndex)) continue;
    const ReceiverLighting lighting = analysis.lighting(lightId, receiver.id);
    if (lighting == ReceiverLighting::NotAsked || !analysis.seenByAnyLight(receiver.id)) {
      ++stats.skips.lightPlaneTracesSkipped;  // (counts every such receiver, cut by the plane or not)
      continue;
    }
    const std::size_t n = receiver.vertices.size();
    std::vector<ExactPoint3> crossings;
    bool above = false, below = false;
    for (std::size_t i = 0; i < n; ++i) {
      const ExactPoint3 a = toExact(receiver.vertices[i]), b = toExact(receiver.vertices[(i + 1) % n]);
      const ExactFT fa = f(a), fb = f(b);
      above = above || CGAL::sign(fa) == CGAL::POSITIVE;
      below = below || CGAL::sign(fa) == CGAL::NEGATIVE;
      if (CGAL::sign(fa) == CGAL::ZERO) crossings.push_back(a);
      else if (CGAL::sign(fa) * CGAL::sign(fb) == CGAL::NEGATIVE) crossings.push_back(lerp(a, b, fa / (fa - fb)));
    }
    if (!above || !below || crossings.size() < 2) continue;
    const PlaneChart& chart = meshes[receiver.id].chart();
    std::vector<ExactPoint2> points;
    for (const ExactPoint3& q : crossings) points.push_back(chart.toChart(q));
    const auto [lo, hi] = std::minmax_element(points.begin(), points.end());
    if (*lo == *hi) continue;
    DiscontinuitySurface surface;
    surface.type = EventType::EvLightEdge;
    surface.lightId = lightId;
    surface.receiverPlane = receiver.id;
    surface.pieces.push_back({receiver.id, chart.lift(*lo), chart.lift(*hi)});
    registerSurface(std::move(surface), grid.voxelsOfPolygon(receiver.id), std::nullopt);
  }
}

void DiscontinuityMesher::Impl::addContactEdges() {
  // An update looks only at receivers near a moved object's polygons.
  std::vector<int> receivers;
  if (scope.everything()) {
    for (const ScenePolygon& receiver : frame.polygons) receivers.push_back(receiver.id);
  } else {
    std::vector<int> voxels;
    for (const ScenePolygon& polygon : frame.polygons)
      if (scope.wants(polygon.objectIndex)) {
        const auto& v = grid.voxelsOfPolygon(polygon.id);
        voxels.insert(voxels.end(), v.begin(), v.end());
      }
    std::sort(voxels.begin(), voxels.end());
    voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
    receivers = grid.polygonsNear(voxels);
  }
  for (int receiverId : receivers) {
    if (!analysis.receiverAsked(receiverId) || !analysis.seenByAnyLight(receiverId)) {
      ++stats.skips.contactReceiversSkipped;  // zero on both sides of any contact
      continue;
    }
    const ScenePolygon& receiver = frame.polygons[receiverId];
    const auto& receiverTriangles = triangles[receiver.id];
    if (receiverTriangles.empty()) continue;
    const ExactTriangle& plane = receiverTriangles.front();
    auto onPlane = [&](const Vec3& p) {
      return CGAL::orientation(plane.a, plane.b, plane.c, toExact(p)) == CGAL::COPLANAR;
    };
    std::vector<int> edgesSeen;
    for (int polygonId : grid.polygonsNear(grid.voxelsOfPolygon(receiver.id))) {
      if (polygonId == receiver.id) continue;
      if (!scope.wantsAny({frame.polygons[polygonId].objectIndex, receiver.objectIndex})) continue;
      for (int i = 0; i < topology.polygonSize(polygonId); ++i) {
        const int e = topology.polygonEdge(polygonId, i);
        const TopologyEdge& edge = topology.edges()[e];
        const Vec3& a = topology.vertices()[edge.v0].position;
        const Vec3& b = topology.vertices()[edge.v1].position;
        if (!onPlane(a) || !onPlane(b)) continue;
        if (std::find(edgesSeen.begin(), edgesSeen.end(), e) != edgesSeen.end()) continue;
        bool rises = false;
        for (int face : edge.polygons) {
          for (const Vec3& q : frame.polygons[face].vertices)
            rises = rises || CGAL::orientation(plane.a, plane.b, plane.c, toExact(q)) == CGAL::POSITIVE;
        }
        if (!rises) continue;
        edgesSeen.push_back(e);
        DiscontinuitySurface surface;
        surface.type = EventType::Contact;
        surface.receiverPlane = receiver.id;
        surface.generators.edges = {e};
        surface.pieces.push_back({receiver.id, toExact(a), toExact(b)});
        registerSurface(std::move(surface), grid.voxelsOfPolygon(receiver.id), std::nullopt);
      }
    }
    addCrossingEdges(receiverId);
    addOutlineContactEdges(receiverId);
  }
}

void DiscontinuityMesher::Impl::registerContact(DiscontinuitySurface surface, int receiverId, int polygonId) {
  surface.type = EventType::Contact;
  surface.receiverPlane = receiverId;
  for (int i = 0; i < topology.polygonSize(polygonId); ++i)
    surface.generators.edges.push_back(topology.polygonEdge(polygonId, i));
  registerSurface(std::move(surface), grid.voxelsOfPolygon(receiverId), std::nullopt);
}

void DiscontinuityMesher::Impl::addOutlineContactEdges(int receiverId) {
  // A polygon F holding a stretch S of the receiver's outline, reaching in
  // front of the receiver: as a receiver point nears S, F fills every
  // direction between the receiver's plane and its own on the far side of
  // F's plane, so a light beyond F's plane is hidden more and more, and where
  // S ends (F's edge crossing the outline) irradiance has no limit, as at the
  // end of a contact edge. S is that contact (D0), on the outline.
  const ScenePolygon& receiver = frame.polygons[receiverId];
  if (triangles[receiverId].empty()) return;
  const ExactTriangle& front = triangles[receiverId].front();
  std::vector<ExactPoint3> corners;
  for (const Vec3& v : receiver.vertices) corners.push_back(toExact(v));
  std::vector<ExactPoint3> lightCorners;
  for (std::size_t l = 0; l < lights.size(); ++l)
    if (castsFor(static_cast<int>(l)))
      lightCorners.insert(lightCorners.end(), lights[l].exactVertices.begin(), lights[l].exactVertices.end());
  for (int polygonId : grid.polygonsNear(grid.voxelsOfPolygon(receiverId))) {
    if (polygonId == receiverId) continue;
    if (!scope.wantsAny({frame.polygons[polygonId].objectIndex, receiver.objectIndex})) continue;
    DiscontinuitySurface surface;
    for (const ExactTriangle& t : triangles[polygonId]) {
      auto side = [&](const ExactPoint3& q) { return CGAL::orientation(t.a, t.b, t.c, q); };
      // The receiver's side of t's plane (none: coplanar, F lies on it).
      CGAL::Orientation inside = CGAL::COPLANAR;
      for (const ExactPoint3& q : corners)
        if ((inside = side(q)) != CGAL::COPLANAR) break;
      if (inside == CGAL::COPLANAR) continue;
      const bool lightBeyond = std::any_of(lightCorners.begin(), lightCorners.end(),
                                           [&](const ExactPoint3& q) { return side(q) == -inside; });
      bool inFront = false;
      for (const ExactPoint3* q : {&t.a, &t.b, &t.c})
        inFront = inFront || CGAL::orientation(front.a, front.b, front.c, *q) == CGAL::POSITIVE;
      if (!lightBeyond || !inFront) continue;
      for (std::size_t i = 0; i < corners.size(); ++i) {
        const ExactPoint3& a = corners[i];
        const ExactPoint3& b = corners[(i + 1) % corners.size()];
        if (a == b || side(a) != CGAL::COPLANAR || side(b) != CGAL::COPLANAR) continue;
        const auto hit = CGAL::intersection(ExactSegment3(a, b), ExactKernel::Triangle_3(t.a, t.b, t.c));
        if (!hit) continue;
        if (const ExactSegment3* s = boost::get<ExactSegment3>(&*hit))
          surface.pieces.push_back({receiverId, s->source(), s->target()});
      }
    }
    if (!surface.pieces.empty()) registerContact(std::move(surface), receiverId, polygonId);
  }
}

void DiscontinuityMesher::Impl::addCrossingEdges(int receiverId) {
  // Where another polygon passes through the receiver (interpenetrating
  // objects, an object sunk into the floor), the receiver's points on its
  // two sides see the light past it from either side: irradiance jumps
  // (D0) along the crossing. The receiver's plane is its chart's, the one
  // its mesh points lie on.
  const ScenePolygon& receiver = frame.polygons[receiverId];
  const ReceiverMesh& mesh = meshes[receiverId];
  const PlaneChart& chart = mesh.chart();
  std::vector<int> corners;
  for (int i = 0; i < topology.polygonSize(receiverId); ++i) corners.push_back(topology.polygonVertex(receiverId, i));
  std::sort(corners.begin(), corners.end());
  const std::vector<ExactPoint2>& outline = mesh.outline();
  for (int polygonId : grid.polygonsNear(grid.voxelsOfPolygon(receiverId))) {
    if (polygonId == receiverId) continue;
    if (!scope.wantsAny({frame.polygons[polygonId].objectIndex, receiver.objectIndex})) continue;
    // Polygons meeting the receiver at a corner or along an edge of its
    // object: they meet it on its outline, and the receiver's plane (its
    // chart's, from doubles) may hold their shared corners only nearly.
    bool adjacent = false;
    for (int i = 0; i < topology.polygonSize(polygonId) && !adjacent; ++i)
      adjacent = std::binary_search(corners.begin(), corners.end(), topology.polygonVertex(polygonId, i));
    if (adjacent) continue;
    // The receiver must reach across the polygon's plane too (its own
    // corners, not its chart): a polygon merely touching it along its
    // outline (a slab resting on the floor) does not pass through it.
    if (triangles[polygonId].empty() || triangles[receiverId].empty()) continue;
    auto straddles = [&](const ExactTriangle& plane, const std::vector<Vec3>& corners3) {
      bool above = false, below = false;
      for (const Vec3& q : corners3) {
        const CGAL::Orientation o = CGAL::orientation(plane.a, plane.b, plane.c, toExact(q));
        above = above || o == CGAL::POSITIVE;
        below = below || o == CGAL::NEGATIVE;
      }
      return above && below;
    };
    if (!straddles(triangles[polygonId].front(), receiver.vertices) ||
        !straddles(triangles[receiverId].front(), frame.polygons[polygonId].vertices))
      continue;
    DiscontinuitySurface surface;
    for (const ExactTriangle& t : triangles[polygonId]) {
      const auto cut = cutTriangle(t, chart.plane());
      if (!cut) continue;
      for (const ExactSegment2& piece : clipSegmentToPolygon(chart.toChart(cut->first), chart.toChart(cut->second), outline)) {
        // Only where it passes through the receiver, not along its outline.
        const ExactPoint2 middle = CGAL::midpoint(piece.source(), piece.target());
        if (CGAL::bounded_side_2(outline.begin(), outline.end(), middle, ExactKernel()) != CGAL::ON_BOUNDED_SIDE) continue;
        surface.pieces.push_back({receiverId, chart.lift(piece.source()), chart.lift(piece.target())});
      }
    }
    if (!surface.pieces.empty()) registerContact(std::move(surface), receiverId, polygonId);
  }
}

void DiscontinuityMesher::Impl::checkpoint(double fraction) const {
  if (!building || !options.progress) return;
  if (!options.progress(std::min(1.0, std::max(0.0, fraction))))
    throw OperationCancelled("discontinuity mesh: cancelled");
}

void DiscontinuityMesher::Impl::castingProgress(int lightId, double step) const {
  // Progress of a full build: casting is about 80 % of it, insertion the
  // rest; each light's casting in eight steps.
  checkpoint(0.8 * (lightId + step / 8.0) / static_cast<double>(std::max<std::size_t>(1, lights.size())));
}

void DiscontinuityMesher::Impl::castAllFamilies() {
  const int count = static_cast<int>(lights.size());
  eevPairs.assign(lights.size(), {});
  for (int l = 0; l < count; ++l) {
    auto at = [&](int step) { castingProgress(l, step); };
    std::set<EeeKey> eee;
    at(0);
    castLightVertexSurfaces(l);
    at(1);
    castLightEdgeSurfaces(l);
    castLightCutSurfaces(l);
    at(2);
    castFacePlaneSurfaces(l);
    castNonEmitterSurfaces(l, eee);
    castCrossingPointSurfaces(l);
    at(3);
    collectVeeCandidates(l, eee);
    collectCutEeeCandidates(l, eee);
    castEeeSurfaces(l, eee);
    castEeeTripleSurfaces(l);
    at(6);
    if (scope.everything()) addHorizonEvents(l);  // an update diffs them per receiver
    addLightPlaneTraces(l);
    at(7);
  }
  addContactEdges();
}

void DiscontinuityMesher::Impl::insertPending() {
  for (std::size_t r = 0; r < meshes.size(); ++r) {
    if (r % 16 == 0) checkpoint(0.8 + 0.2 * static_cast<double>(r) / static_cast<double>(meshes.size()));
    if (!pending[r].empty()) meshes[r].insertSegments(pending[r]);
    pending[r].clear();
  }
}

void DiscontinuityMesher::Impl::countSurfaces() {
  stats.surfacesByType = {};
  stats.contactEdges = 0;
  for (const DiscontinuitySurface& surface : surfaces) {
    if (surface.removed || surface.pieces.empty()) continue;
    ++stats.surfacesByType[static_cast<int>(surface.type)];
    if (surface.type == EventType::Contact) ++stats.contactEdges;
  }
}

void DiscontinuityMesher::Impl::build() {
  const auto start = std::chrono::steady_clock::now();
  scope = CastScope{};
  building = true;
  castAllFamilies();
  stats.secondsEnumerateAndCast = secondsSince(start);
  const auto insertStart = std::chrono::steady_clock::now();
  insertPending();
  countSurfaces();
  stats.secondsInsert = secondsSince(insertStart);
  for (int l = 0; l < static_cast<int>(lights.size()); ++l) stats.skips.lightsNotAsked += castsFor(l) ? 0 : 1;
  stats.intersectionListBytes = 0;
  for (const DiscontinuitySurface& s : surfaces) stats.intersectionListBytes += s.intersections.capacity() * sizeof(IntersectedTriangle);
  stats.voxelSurfaceListBytes = grid.surfaceListBytes();
  checkpoint(1.0);
  building = false;
}

DiscontinuityMesher::DiscontinuityMesher(const Scene& scene, const FrameGeometry& frame, MesherOptions options)
    : impl_(std::make_unique<Impl>(scene, frame, options)) {}
DiscontinuityMesher::~DiscontinuityMesher() = default;
void DiscontinuityMesher::build() { impl_->build(); }
UpdateReport DiscontinuityMesher::update(const FrameGeometry& next) {
  const auto start = std::chrono::steady_clock::now();
  bool moved = next.polygons.size() != impl_->frame.polygons.size();
  for (std::size_t i = 0; !moved && i < next.polygons.size(); ++i)
    moved = next.polygons[i].vertices != impl_->frame.polygons[i].vertices;
  UpdateReport report;
  if (moved && !impl_->incrementalStructures) {
    report.reason = "no incremental structures (no dynamic object, keepForEditing off): recomputed from scratch";
  } else {
    if (moved) {
      impl_->previousAnalysis = impl_->analysis;  // what the stored surfaces were cast under
      impl_->analyse(next, &impl_->frame);        // the update's casts decide with the new frame's
    }
    report = impl_->update(next);
  }
  if (report.incremental) return report;
  // The update could not go incrementally (report.reason): from scratch.
  const Scene& scene = impl_->scene;
  const MesherOptions options = impl_->options;
  impl_ = std::make_unique<Impl>(scene, next, options);
  impl_->build();
  report.motionVolumes.clear();
  report.modifiedRegions.clear();
  report.editedReceivers.clear();
  for (const ScenePolygon& polygon : next.polygons) report.editedReceivers.push_back(polygon.id);
  report.rebuiltReceivers = report.editedReceivers;
  report.secondsTotal = secondsSince(start);
  return report;
}
const FrameGeometry& DiscontinuityMesher::frame() const { return impl_->frame; }
void DiscontinuityMesher::clearModifiedFaces() {
  for (ReceiverMesh& mesh : impl_->meshes) mesh.clearModified();
}
const std::vector<DiscontinuitySurface>& DiscontinuityMesher::surfaces() const { return impl_->surfaces; }
const ReceiverMesh& DiscontinuityMesher::mesh(int polygonId) const { return impl_->meshes.at(polygonId); }
const std::vector<ReceiverMesh>& DiscontinuityMesher::meshes() const { return impl_->meshes; }
const MesherStats& DiscontinuityMesher::stats() const { return impl_->stats; }
const UniformGrid& DiscontinuityMesher::grid() const { return impl_->grid; }
const SceneTopology& DiscontinuityMesher::topology() const { return impl_->topology; }
const SceneAnalysis& DiscontinuityMesher::analysis() const { return impl_->analysis; }

}  // namespace penumbra
