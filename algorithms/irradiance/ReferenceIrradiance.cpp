#include "irradiance/ReferenceIrradiance.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"
#include "geometry/PolygonTriangulation.h"
#include "irradiance/Lambert.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

using Polygon2 = CGAL::Polygon_2<ExactKernel>;
using PolygonWithHoles2 = CGAL::Polygon_with_holes_2<ExactKernel>;
using PolygonSet2 = CGAL::Polygon_set_2<ExactKernel>;
using Label = RegionVertexLabel;

/// Sutherland–Hodgman against f ≥ 0 on a convex polygon; exact throughout.
std::vector<ExactPoint3> clipConvex(const std::vector<ExactPoint3>& polygon, const ExactAffine& f) {
  std::vector<ExactPoint3> out;
  const std::size_t n = polygon.size();
  if (n == 0) return out;
  std::vector<ExactFT> value(n);
  std::vector<CGAL::Sign> sign(n);
  for (std::size_t i = 0; i < n; ++i) {
    value[i] = f(polygon[i]);
    sign[i] = CGAL::sign(value[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (sign[i] != CGAL::NEGATIVE) out.push_back(polygon[i]);
    if (sign[i] * sign[j] == CGAL::NEGATIVE)
      out.push_back(lerp(polygon[i], polygon[j], value[i] / (value[i] - value[j])));
  }
  return out;
}

struct PreparedLight {
  PlaneChart chart;  // positive on the emitting side
  std::vector<ExactPoint3> vertices;  // exactly on chart.plane
  Vec3 unitNormal;
  double radiance = 0.0;
  std::vector<bool> polygonInPlane;  // contract: such polygons do not occlude this light
};

struct OccluderTriangle {
  int polygonId = 0;
  Vec3 a, b, c;
  Box3 bounds;
};

/// A vertex of the horizon-clipped light polygon C and the edge leaving it.
struct ClippedLightVertex {
  ExactPoint3 point;
  Label label;
  int edgeLightIndex = -1;  // light edge carrying the edge to the next vertex; -1: horizon
};

std::vector<Vec3> edgeKey(const Vec3& a, const Vec3& b) {
  return a < b ? std::vector<Vec3>{a, b} : std::vector<Vec3>{b, a};
}

void sortUnique(std::vector<std::vector<Vec3>>& keys) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

std::vector<Vec3> flatten(const std::vector<std::vector<Vec3>>& keys) {
  std::vector<Vec3> flat;
  for (const auto& k : keys) flat.insert(flat.end(), k.begin(), k.end());
  return flat;
}

/// Drops repeated and collinear vertices; returns a counter-clockwise polygon
/// or an empty one when nothing with area remains.
Polygon2 cleanConvexPolygon(const std::vector<ExactPoint2>& input) {
  std::vector<ExactPoint2> points;
  for (const ExactPoint2& q : input)
    if (points.empty() || points.back() != q) points.push_back(q);
  while (points.size() > 1 && points.front() == points.back()) points.pop_back();
  bool changed = true;
  while (changed && points.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < points.size() && points.size() >= 3; ++i) {
      const std::size_t n = points.size();
      if (CGAL::collinear(points[(i + n - 1) % n], points[i], points[(i + 1) % n])) {
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  if (points.size() < 3) return {};
  Polygon2 polygon(points.begin(), points.end());
  if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
  return polygon;
}

std::string kindName(Label::Kind kind) {
  switch (kind) {
    case Label::Kind::LightVertex: return "LV";
    case Label::Kind::HorizonVertex: return "HV";
    case Label::Kind::LightEdgeOccluderEdge: return "LE*OE";
    case Label::Kind::HorizonOccluderEdge: return "H*OE";
    case Label::Kind::OccluderVertex: return "OV";
    case Label::Kind::OccluderEdgeCrossing: return "OE*OE";
  }
  return "?";
}

}  // namespace

bool RegionVertexLabel::operator==(const RegionVertexLabel& o) const {
  return kind == o.kind && a == o.a && features == o.features;
}

bool RegionVertexLabel::operator<(const RegionVertexLabel& o) const {
  if (kind != o.kind) return kind < o.kind;
  if (a != o.a) return a < o.a;
  return features < o.features;
}

std::string RegionVertexLabel::toString() const {
  std::ostringstream out;
  out.precision(17);
  out << kindName(kind);
  if (a >= 0) out << '[' << a << ']';
  for (const Vec3& f : features) out << '(' << f.x << ',' << f.y << ',' << f.z << ')';
  return out.str();
}

std::string VisibleRegion::aspectKey() const {
  std::vector<std::string> loopKeys;
  for (const RegionLoop& loop : loops) {
    std::vector<std::string> names;
    for (const Label& l : loop.labels) names.push_back(l.toString());
    // A cycle has no first vertex: rotate to the smallest label.
    if (!names.empty()) {
      const auto first = std::min_element(names.begin(), names.end());
      std::rotate(names.begin(), first, names.end());
    }
    std::string key = loop.hole ? "hole:" : "outer:";
    for (const std::string& n : names) key += n + ";";
    loopKeys.push_back(key);
  }
  std::sort(loopKeys.begin(), loopKeys.end());
  std::string key;
  for (const std::string& k : loopKeys) key += k + "\n";
  return key;
}

struct ReferenceIrradiance::Impl {
  const Scene& scene;
  const FrameGeometry& frame;
  std::vector<PreparedLight> lights;
  std::vector<OccluderTriangle> triangles;

  Impl(const Scene& s, const FrameGeometry& f) : scene(s), frame(f) {
    for (const ScenePolygon& polygon : frame.polygons) {
      for (const auto& t : triangulatePolygon(polygon.vertices, polygon.normal)) {
        OccluderTriangle tri{polygon.id, polygon.vertices[t[0]], polygon.vertices[t[1]],
                             polygon.vertices[t[2]], {}};
        tri.bounds.add(tri.a);
        tri.bounds.add(tri.b);
        tri.bounds.add(tri.c);
        triangles.push_back(tri);
      }
    }
    const double inPlaneTolerance = 1e-9 * scene.size;
    for (const Light& light : scene.lights) {
      PreparedLight prepared;
      const PolygonPlane plane = polygonPlane(light.polygon);
      const Vec3 centroid = plane.centroid;
      prepared.unitNormal = plane.normal;
      prepared.chart = PlaneChart(prepared.unitNormal, centroid);
      for (const Vec3& v : light.polygon) {
        const ExactPoint2 uv = prepared.chart.toChart(toExact(v));
        prepared.vertices.push_back(prepared.chart.lift(uv));
      }
      prepared.radiance = light.radiance;
      prepared.polygonInPlane.resize(frame.polygons.size(), false);
      for (const ScenePolygon& polygon : frame.polygons) {
        bool inPlane = true;
        for (const Vec3& v : polygon.vertices)
          inPlane = inPlane && std::fabs(dot(prepared.unitNormal, v - centroid)) <= inPlaneTolerance;
        prepared.polygonInPlane[polygon.id] = inPlane;
      }
      lights.push_back(std::move(prepared));
    }
  }

  VisibleRegion compute(const Vec3& p, int receiverId, int lightIndex, bool withLabels) const;
};

VisibleRegion ReferenceIrradiance::Impl::compute(const Vec3& p, int receiverId, int lightIndex,
                                                 bool withLabels) const {
  VisibleRegion region;
  region.lightIndex = lightIndex;
  const PreparedLight& light = lights.at(static_cast<std::size_t>(lightIndex));
  const ScenePolygon& receiver = frame.polygons.at(static_cast<std::size_t>(receiverId));
  const ExactPoint3 apex = toExact(p);
  const ExactFT apexHeight = light.chart.plane()(apex);
  if (CGAL::sign(apexHeight) != CGAL::POSITIVE) return region;  // behind the emitter

  // C: the light clipped to the receiver's front half-space (the horizon).
  const ExactAffine horizon = planeThrough(receiver.normal, p);
  std::vector<ClippedLightVertex> clipped;
  {
    const std::size_t n = light.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const ExactFT hi = horizon(light.vertices[i]), hj = horizon(light.vertices[j]);
      const CGAL::Sign si = CGAL::sign(hi), sj = CGAL::sign(hj);
      if (si != CGAL::NEGATIVE) {
        ClippedLightVertex v{light.vertices[i], {}, static_cast<int>(i)};
        v.label.kind = Label::Kind::LightVertex;
        v.label.a = static_cast<int>(i);
        // From a vertex on the horizon the boundary of C follows the horizon
        // unless the light edge climbs back in front.
        if (si == CGAL::ZERO && sj != CGAL::POSITIVE) v.edgeLightIndex = -1;
        clipped.push_back(v);
      }
      if (si * sj == CGAL::NEGATIVE) {
        ClippedLightVertex v{lerp(light.vertices[i], light.vertices[j], hi / (hi - hj)), {}, -1};
        v.label.kind = Label::Kind::HorizonVertex;
        v.label.a = static_cast<int>(i);
        if (si == CGAL::NEGATIVE) v.edgeLightIndex = static_cast<int>(i);  // entering: runs on edge i
        clipped.push_back(v);
      }
    }
  }
  std::vector<ExactPoint2> clippedChart;
  for (const auto& v : clipped) clippedChart.push_back(light.chart.toChart(v.point));
  const Polygon2 lightPolygon = cleanConvexPolygon(clippedChart);
  if (lightPolygon.size() < 3) return region;

  // The shaft: half-spaces through the apex and each edge of C, plus the light plane.
  std::vector<ExactAffine> shaft;
  {
    std::vector<ExactPoint3> corners;
    for (auto it = lightPolygon.vertices_begin(); it != lightPolygon.vertices_end(); ++it)
      corners.push_back(light.chart.lift(*it));
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      ExactPlane3 side(apex, corners[i], corners[(i + 1) % n]);
      if (side.oriented_side(corners[(i + 2) % n]) == CGAL::ON_NEGATIVE_SIDE) side = side.opposite();
      shaft.push_back(affineOf(side));
    }
    shaft.push_back(light.chart.plane());
  }
  Box3 shaftBounds;
  shaftBounds.add(p);
  for (auto it = lightPolygon.vertices_begin(); it != lightPolygon.vertices_end(); ++it)
    shaftBounds.add(toVec3(light.chart.lift(*it)));
  // Bounding boxes only cull; the margin covers rounding of the lifted corners.
  const double margin = 1e-9 * (scene.size + norm(p));
  shaftBounds.lo -= Vec3{margin, margin, margin};
  shaftBounds.hi += Vec3{margin, margin, margin};

  const double behindTolerance = 1e-12 * scene.size;
  std::vector<bool> behindReceiver(frame.polygons.size(), false);
  for (const ScenePolygon& polygon : frame.polygons) {
    if (!polygon.bounds.overlaps(shaftBounds)) continue;
    bool behind = true;
    for (const Vec3& v : polygon.vertices) behind = behind && dot(receiver.normal, v - receiver.centroid) <= behindTolerance;
    behindReceiver[polygon.id] = behind;
  }
  std::vector<Polygon2> shadows;
  std::vector<int> occluderIds;
  using FilteredPoint = FilteredKernel::Point_3;
  const FilteredPoint filteredApex = toFiltered(p);
  for (const OccluderTriangle& tri : triangles) {
    // The receiver never hides its own points, even where rounding puts p a
    // hair behind its plane; nor does a polygon lying wholly behind the
    // receiver's plane (a neighbour across a convex edge): the shaft is in
    // front of that plane, and only rounding could make such a polygon cut it.
    if (tri.polygonId == receiverId || behindReceiver[tri.polygonId]) continue;
    if (light.polygonInPlane[tri.polygonId] || !tri.bounds.overlaps(shaftBounds)) continue;
    // A triangle whose plane holds the apex is seen edge-on: the open segment
    // from p to a light point meets it in no more than a point.
    if (CGAL::orientation(toFiltered(tri.a), toFiltered(tri.b), toFiltered(tri.c), filteredApex) ==
        CGAL::COPLANAR)
      continue;
    std::vector<ExactPoint3> piece{toExact(tri.a), toExact(tri.b), toExact(tri.c)};
    for (const ExactAffine& halfSpace : shaft) {
      piece = clipConvex(piece, halfSpace);
      if (piece.size() < 3) break;
    }
    if (piece.size() < 3) continue;
    std::vector<ExactPoint2> projected;
    for (const ExactPoint3& q : piece) {
      const ExactFT t = apexHeight / (apexHeight - light.chart.plane()(q));
      projected.push_back(light.chart.toChart(lerp(apex, q, t)));
    }
    Polygon2 shadow = cleanConvexPolygon(projected);
    if (shadow.size() < 3) continue;
    shadows.push_back(std::move(shadow));
    if (occluderIds.empty() || occluderIds.back() != tri.polygonId) occluderIds.push_back(tri.polygonId);
  }

  PolygonSet2 visible(lightPolygon);
  if (!shadows.empty()) {
    PolygonSet2 hidden;
    hidden.join(shadows.begin(), shadows.end());
    visible.difference(hidden);
  }
  std::vector<PolygonWithHoles2> parts;
  visible.polygons_with_holes(std::back_inserter(parts));

  // Occluder features for labels: original polygon edges, not triangulation diagonals.
  std::vector<std::pair<Vec3, Vec3>> occluderEdges;
  std::vector<Vec3> occluderVertices;
  if (withLabels) {
    std::sort(occluderIds.begin(), occluderIds.end());
    occluderIds.erase(std::unique(occluderIds.begin(), occluderIds.end()), occluderIds.end());
    for (int id : occluderIds) {
      const auto& vertices = frame.polygons[static_cast<std::size_t>(id)].vertices;
      for (std::size_t i = 0; i < vertices.size(); ++i) {
        occluderVertices.push_back(vertices[i]);
        occluderEdges.emplace_back(vertices[i], vertices[(i + 1) % vertices.size()]);
      }
    }
  }

  auto labelOf = [&](const ExactPoint2& q) {
    Label label;
    for (const auto& v : clipped)
      if (light.chart.toChart(v.point) == q) return v.label;
    int onLightEdge = -2;  // -2: not on the boundary of C, -1: on the horizon
    for (std::size_t i = 0; i < clipped.size() && onLightEdge == -2; ++i) {
      const ExactSegment2 edge(light.chart.toChart(clipped[i].point),
                               light.chart.toChart(clipped[(i + 1) % clipped.size()].point));
      if (edge.has_on(q)) onLightEdge = clipped[i].edgeLightIndex;
    }
    const ExactPoint3 lifted = light.chart.lift(q);
    const ExactSegment3 ray(apex, lifted);
    std::vector<std::vector<Vec3>> vertexKeys, edgeKeys;
    for (const Vec3& v : occluderVertices)
      if (ray.has_on(toExact(v))) vertexKeys.push_back({v});
    if (vertexKeys.empty()) {
      for (const auto& [a, b] : occluderEdges) {
        const ExactPoint3 ea = toExact(a), eb = toExact(b);
        if (CGAL::coplanar(apex, lifted, ea, eb) && CGAL::do_intersect(ray, ExactSegment3(ea, eb)))
          edgeKeys.push_back(edgeKey(a, b));
      }
    }
    sortUnique(vertexKeys);
    sortUnique(edgeKeys);
    if (!vertexKeys.empty()) {
      label.kind = Label::Kind::OccluderVertex;
      label.features = flatten(vertexKeys);
    } else if (onLightEdge >= 0) {
      label.kind = Label::Kind::LightEdgeOccluderEdge;
      label.a = onLightEdge;
      label.features = flatten(edgeKeys);
    } else if (onLightEdge == -1) {
      label.kind = Label::Kind::HorizonOccluderEdge;
      label.features = flatten(edgeKeys);
    } else {
      label.kind = Label::Kind::OccluderEdgeCrossing;
      label.features = flatten(edgeKeys);
    }
    return label;
  };

  auto addLoop = [&](const Polygon2& boundary, bool hole) {
    std::vector<ExactPoint2> corners(boundary.vertices_begin(), boundary.vertices_end());
    // Vertices where the boundary runs straight on are no events: drop them.
    std::vector<ExactPoint2> kept;
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i)
      if (!CGAL::collinear(corners[(i + n - 1) % n], corners[i], corners[(i + 1) % n]))
        kept.push_back(corners[i]);
    if (kept.size() < 3) return;
    RegionLoop loop;
    loop.hole = hole;
    for (const ExactPoint2& q : kept) {
      loop.vertices.push_back(toVec3(light.chart.lift(q)));
      if (withLabels) loop.labels.push_back(labelOf(q));
    }
    region.loops.push_back(std::move(loop));
  };

  double factor = 0.0;
  for (const PolygonWithHoles2& part : parts) {
    addLoop(part.outer_boundary(), false);
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) addLoop(*hole, true);
  }
  // Outer loops wind one way and holes the other in the chart, so the signed
  // sum is the visible solid-angle factor up to one common sign.
  for (const RegionLoop& loop : region.loops)
    factor += lambertLoopFactor(p, receiver.normal, loop.vertices);
  region.irradiance = light.radiance * std::fabs(factor);
  return region;
}

ReferenceIrradiance::ReferenceIrradiance(const Scene& scene, const FrameGeometry& frame)
    : impl_(std::make_unique<Impl>(scene, frame)) {}

ReferenceIrradiance::~ReferenceIrradiance() = default;

VisibleRegion ReferenceIrradiance::visibleRegion(const Vec3& p, int receiverId, int lightIndex) const {
  return impl_->compute(p, receiverId, lightIndex, true);
}

double ReferenceIrradiance::irradiance(const Vec3& p, int receiverId) const {
  double total = 0.0;
  for (std::size_t i = 0; i < impl_->lights.size(); ++i)
    total += impl_->compute(p, receiverId, static_cast<int>(i), false).irradiance;
  return total;
}

}  // namespace penumbra
