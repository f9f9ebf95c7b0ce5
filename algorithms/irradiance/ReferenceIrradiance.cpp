#include "irradiance/ReferenceIrradiance.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <optional>
#include <sstream>

#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"
#include "geometry/PolygonTriangulation.h"
#include "grid/UniformGrid.h"
#include "irradiance/Lambert.h"
#include "scene/HidingRule.h"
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

/// What the clipping handles as one: a whole polygon when it is exactly
/// planar and strictly convex (most are: one shadow instead of one per
/// triangle, and no diagonal in the boolean), else one of its triangles.
struct OccluderPiece {
  int polygonId = 0;
  std::vector<Vec3> corners;
  Box3 bounds;
};

/// A closed convex object (a box, a prism): where it lies wholly between a
/// point's level and the light, its shadow is the convex hull of its
/// projected vertices, one polygon instead of one per front face (whose
/// shared edges are degenerate overlaps the boolean resolves exactly, at a
/// cost).
struct ConvexSolid {
  int objectIndex = -1;
  std::vector<int> polygons;
  std::vector<Vec3> vertices;  // each once
  Box3 bounds;
};

/// Exact: every vertex in the plane of the first three, every vertex
/// strictly on one side of every edge's line.
bool planarAndStrictlyConvex(const std::vector<Vec3>& vertices) {
  using FilteredPoint = FilteredKernel::Point_3;
  std::vector<FilteredPoint> v;
  for (const Vec3& q : vertices) v.push_back(toFiltered(q));
  const std::size_t n = v.size();
  if (n < 3 || CGAL::collinear(v[0], v[1], v[2])) return false;
  for (std::size_t i = 3; i < n; ++i)
    if (CGAL::orientation(v[0], v[1], v[2], v[i]) != CGAL::COPLANAR) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const FilteredPoint& a = v[i];
    const FilteredPoint& b = v[(i + 1) % n];
    const FilteredPoint& r = v[(i + 2) % n];
    if (CGAL::collinear(a, b, r)) return false;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && j != (i + 1) % n && CGAL::coplanar_orientation(a, b, r, v[j]) != CGAL::POSITIVE) return false;
  }
  return true;
}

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
    if (points.empty() || !samePoint(points.back(), q)) points.push_back(q);
  while (points.size() > 1 && samePoint(points.front(), points.back())) points.pop_back();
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

/// A point strictly inside a part, exactly: on the horizontal line halfway
/// between its lowest vertex and the next vertex height (no vertex lies on
/// it), midway between the first two boundary crossings.
ExactPoint2 pointInside(const PolygonWithHoles2& part) {
  std::vector<const Polygon2*> rings{&part.outer_boundary()};
  for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) rings.push_back(&*hole);
  ExactFT low = part.outer_boundary().vertex(0).y();
  for (auto v = part.outer_boundary().vertices_begin(); v != part.outer_boundary().vertices_end(); ++v)
    low = std::min(low, v->y());
  std::optional<ExactFT> next;
  for (const Polygon2* ring : rings)
    for (auto v = ring->vertices_begin(); v != ring->vertices_end(); ++v)
      if (v->y() > low && (!next || v->y() < *next)) next = v->y();
  const ExactFT y = (low + *next) / 2;
  std::vector<ExactFT> crossings;
  for (const Polygon2* ring : rings)
    for (auto e = ring->edges_begin(); e != ring->edges_end(); ++e) {
      const ExactPoint2 &a = e->source(), &b = e->target();
      if ((a.y() < y) != (b.y() < y)) crossings.push_back(a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()));
    }
  std::sort(crossings.begin(), crossings.end());
  return ExactPoint2((crossings[0] + crossings[1]) / 2, y);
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

std::string loopKey(const RegionLoop& loop) {
  std::vector<std::string> names;
  for (const Label& l : loop.labels) names.push_back(l.toString());
  // A cycle has no first vertex: rotate to the smallest label.
  if (!names.empty()) {
    const auto first = std::min_element(names.begin(), names.end());
    std::rotate(names.begin(), first, names.end());
  }
  std::string key = loop.hole ? "hole:" : "outer:";
  for (const std::string& n : names) key += n + ";";
  return key;
}

std::string VisibleRegion::aspectKey() const {
  std::vector<std::string> loopKeys;
  for (const RegionLoop& loop : loops) loopKeys.push_back(loopKey(loop));
  std::sort(loopKeys.begin(), loopKeys.end());
  std::string key;
  for (const std::string& k : loopKeys) key += k + "\n";
  return key;
}

struct ReferenceIrradiance::Impl {
  const Scene& scene;
  const FrameGeometry& frame;
  std::vector<PreparedLight> lights;
  std::vector<OccluderPiece> pieces;
  std::vector<std::size_t> firstPiece;  // polygon id → its pieces [first[id], first[id + 1])
  std::vector<ConvexSolid> solids;
  std::vector<int> solidOfPolygon;  // index into solids, -1 for none
  std::vector<std::vector<int>> polygonsOfObject;
  /// The polygons by voxel: a clipping visits those near its shaft, not the
  /// scene, so that its cost follows the shaft, not the polygon count.
  std::optional<UniformGrid> occluderGrid;

  /// Sorted ids of the polygons listed in the voxels of `box` that
  /// `outside` (conservative) does not rule out.
  template <class Outside>
  std::vector<int> polygonsNear(const Box3& box, const Outside& outside) const {
    if (!occluderGrid) return {};
    const UniformGrid& grid = *occluderGrid;
    std::vector<int> voxels;
    for (int voxel : grid.voxelsOfBox(box)) {
      const Box3 b = grid.voxelBounds(voxel);
      std::vector<Vec3> corners;
      for (int c = 0; c < 8; ++c)
        corners.push_back({(c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z});
      if (!outside(corners)) voxels.push_back(voxel);
    }
    return grid.polygonsNear(voxels);
  }

  /// visibleRegionAmong's restriction: the objects clipped, and which loops
  /// are known.
  struct Among {
    const std::vector<int>& objects;
    const std::function<bool(const std::string&)>& known;
    int& hiddenParts;
    bool has(int objectIndex) const { return std::binary_search(objects.begin(), objects.end(), objectIndex); }
  };

  Impl(const Scene& s, const FrameGeometry& f) : scene(s), frame(f) {
    polygonsOfObject.resize(scene.objects.size());
    for (const ScenePolygon& polygon : frame.polygons) {
      polygonsOfObject.at(polygon.objectIndex).push_back(polygon.id);
      firstPiece.push_back(pieces.size());
      auto addPiece = [&](std::vector<Vec3> corners) {
        OccluderPiece piece{polygon.id, std::move(corners), {}};
        for (const Vec3& q : piece.corners) piece.bounds.add(q);
        pieces.push_back(std::move(piece));
      };
      if (planarAndStrictlyConvex(polygon.vertices)) {
        addPiece(polygon.vertices);
        continue;
      }
      for (const auto& t : triangulatePolygon(polygon.vertices, polygon.normal))
        addPiece({polygon.vertices[t[0]], polygon.vertices[t[1]], polygon.vertices[t[2]]});
    }
    firstPiece.push_back(pieces.size());
    findConvexSolids();
    solidOfPolygon.assign(frame.polygons.size(), -1);
    for (std::size_t i = 0; i < solids.size(); ++i)
      for (int id : solids[i].polygons) solidOfPolygon[id] = static_cast<int>(i);
    Box3 all;
    for (const ScenePolygon& polygon : frame.polygons) all.add(polygon.bounds);
    if (!all.empty()) {
      const int side = std::clamp(static_cast<int>(std::lround(std::cbrt(frame.polygons.size()))), 1, 32);
      occluderGrid.emplace(all, std::array<int, 3>{side, side, side});
      for (const ScenePolygon& polygon : frame.polygons) occluderGrid->insertPolygon(polygon.id, polygon.vertices);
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

  VisibleRegion compute(const Vec3& p, int receiverId, int lightIndex, bool withLabels,
                        const Among* among = nullptr) const;

  /// Whether a polygon of an object `among` leaves out hides the light
  /// point q from p (the closed polygon meets the segment).
  bool hiddenByOthers(const ExactPoint3& p, const ExactPoint3& q, const ScenePolygon& receiver, int lightIndex,
                      const Among& among) const;

  /// The objects that are closed convex polyhedra, decided exactly: every
  /// polygon planar and strictly convex (one piece), every edge shared by
  /// exactly two polygons, every vertex on one side of every polygon's plane.
  void findConvexSolids() {
    std::vector<std::vector<int>> byObject(scene.objects.size());
    for (const ScenePolygon& polygon : frame.polygons) byObject.at(polygon.objectIndex).push_back(polygon.id);
    using FilteredPoint = FilteredKernel::Point_3;
    for (std::size_t o = 0; o < byObject.size(); ++o) {
      const std::vector<int>& ids = byObject[o];
      if (ids.size() < 4) continue;
      bool usable = true;
      std::map<std::pair<Vec3, Vec3>, int> edgeUses;
      ConvexSolid solid;
      solid.objectIndex = static_cast<int>(o);
      solid.polygons = ids;
      for (int id : ids) {
        usable = usable && firstPiece[id + 1] == firstPiece[id] + 1 &&
                 pieces[firstPiece[id]].corners.size() == frame.polygons[id].vertices.size();
        const auto& v = frame.polygons[id].vertices;
        for (std::size_t i = 0; i < v.size(); ++i) {
          const Vec3& a = v[i];
          const Vec3& b = v[(i + 1) % v.size()];
          ++edgeUses[a < b ? std::make_pair(a, b) : std::make_pair(b, a)];
          solid.vertices.push_back(a);
        }
      }
      for (const auto& [edge, uses] : edgeUses) usable = usable && uses == 2;
      if (!usable) continue;
      std::sort(solid.vertices.begin(), solid.vertices.end());
      solid.vertices.erase(std::unique(solid.vertices.begin(), solid.vertices.end()), solid.vertices.end());
      for (int id : ids) {
        const auto& v = frame.polygons[id].vertices;
        const FilteredPoint a = toFiltered(v[0]), b = toFiltered(v[1]), c = toFiltered(v[2]);
        bool positive = false, negative = false;
        for (const Vec3& q : solid.vertices) {
          const CGAL::Orientation side = CGAL::orientation(a, b, c, toFiltered(q));
          positive = positive || side == CGAL::POSITIVE;
          negative = negative || side == CGAL::NEGATIVE;
        }
        usable = usable && !(positive && negative);
      }
      if (!usable) continue;
      for (const Vec3& q : solid.vertices) solid.bounds.add(q);
      solids.push_back(std::move(solid));
    }
  }
};

VisibleRegion ReferenceIrradiance::Impl::compute(const Vec3& p, int receiverId, int lightIndex,
                                                 bool withLabels, const Among* among) const {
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
  // The shaft's sides in doubles, to cull pieces wholly outside one of
  // them before the exact clipping (most of those the box lets through). The
  // margin is nine orders of magnitude above the rounding of these planes,
  // so a culled piece provably misses the exact shaft; a side too thin to
  // orient reliably in doubles is not used.
  struct CullPlane {
    Vec3 normal;
    double margin;  // per unit of |v - p| + scene size
  };
  std::vector<CullPlane> cullPlanes;
  {
    std::vector<Vec3> corners;
    for (auto it = lightPolygon.vertices_begin(); it != lightPolygon.vertices_end(); ++it)
      corners.push_back(toVec3(light.chart.lift(*it)));
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 normal = cross(corners[i] - p, corners[(i + 1) % n] - p);
      const Vec3 third = corners[(i + 2) % n] - p;
      const double side = dot(normal, third);
      if (!(std::fabs(side) > 1e-6 * norm(normal) * norm(third))) continue;
      if (side < 0) normal = normal * -1.0;
      cullPlanes.push_back({normal, 1e-9 * norm(normal)});
    }
  }
  auto outsideShaft = [&](const std::vector<Vec3>& corners) {
    for (const CullPlane& plane : cullPlanes) {
      bool outside = true;
      for (const Vec3& v : corners)
        outside = outside && dot(plane.normal, v - p) < -plane.margin * (norm(v - p) + scene.size);
      if (outside) return true;
    }
    return false;
  };

  auto behindReceiver = [&](int polygonId) {
    return hidesNothingOf(frame.polygons[static_cast<std::size_t>(polygonId)], receiver, scene.size);
  };
  std::vector<Polygon2> shadows;
  std::vector<int> occluderIds;
  using FilteredPoint = FilteredKernel::Point_3;
  const FilteredPoint filteredApex = toFiltered(p);
  auto clipPolygon = [&](int polygonId) {
    // The receiver never hides its own points, even where rounding puts p a
    // hair behind its plane; nor does a polygon lying wholly behind the
    // receiver's plane (a neighbour across a convex edge): the shaft is in
    // front of that plane, and only rounding could make such a polygon cut it.
    if (polygonId == receiverId || light.polygonInPlane[polygonId]) return;
    if (!frame.polygons[static_cast<std::size_t>(polygonId)].bounds.overlaps(shaftBounds) || behindReceiver(polygonId))
      return;
    for (std::size_t t = firstPiece[polygonId]; t < firstPiece[polygonId + 1]; ++t) {
      const OccluderPiece& occluder = pieces[t];
      if (!occluder.bounds.overlaps(shaftBounds) || outsideShaft(occluder.corners)) continue;
      // A piece whose plane holds the apex is seen edge-on: the open segment
      // from p to a light point meets it in no more than a point.
      const auto& c = occluder.corners;
      if (CGAL::orientation(toFiltered(c[0]), toFiltered(c[1]), toFiltered(c[2]), filteredApex) == CGAL::COPLANAR)
        continue;
      std::vector<ExactPoint3> piece;
      std::vector<ExactFT> heights;
      bool betweenApexAndLight = true;
      for (const Vec3& q : c) {
        piece.push_back(toExact(q));
        heights.push_back(light.chart.plane()(piece.back()));
        betweenApexAndLight = betweenApexAndLight && CGAL::sign(heights.back()) == CGAL::POSITIVE &&
                              heights.back() < apexHeight;
      }
      // A piece wholly between the apex's level and the light projects
      // whole: its shadow beyond the light changes nothing in light − ∪
      // shadows, so the shaft's sides need not clip it (the exact clipping
      // is most of the cost). Others are clipped to the shaft first.
      if (!betweenApexAndLight) {
        for (const ExactAffine& halfSpace : shaft) {
          piece = clipConvex(piece, halfSpace);
          if (piece.size() < 3) break;
        }
        if (piece.size() < 3) continue;
        heights.clear();
        for (const ExactPoint3& q : piece) heights.push_back(light.chart.plane()(q));
      }
      std::vector<ExactPoint2> projected;
      for (std::size_t i = 0; i < piece.size(); ++i) {
        const ExactFT t = apexHeight / (apexHeight - heights[i]);
        projected.push_back(light.chart.toChart(lerp(apex, piece[i], t)));
      }
      Polygon2 shadow = cleanConvexPolygon(projected);
      if (shadow.size() < 3) continue;
      shadows.push_back(std::move(shadow));
      if (occluderIds.empty() || occluderIds.back() != occluder.polygonId) occluderIds.push_back(occluder.polygonId);
    }
  };
  // The polygons that may meet the shaft (every one where `among` names the
  // objects), and the solids they belong to, in scene order.
  const std::vector<int> nearShaft = among ? std::vector<int>{} : polygonsNear(shaftBounds, outsideShaft);
  std::vector<int> solidsNear;
  if (among) {
    for (std::size_t i = 0; i < solids.size(); ++i) solidsNear.push_back(static_cast<int>(i));
  } else {
    for (int id : nearShaft)
      if (solidOfPolygon[id] >= 0) solidsNear.push_back(solidOfPolygon[id]);
    std::sort(solidsNear.begin(), solidsNear.end());
    solidsNear.erase(std::unique(solidsNear.begin(), solidsNear.end()), solidsNear.end());
  }
  std::vector<int> handled;  // polygons done with their solid
  for (int solidIndex : solidsNear) {
    const ConvexSolid& solid = solids[static_cast<std::size_t>(solidIndex)];
    if (solid.objectIndex == receiver.objectIndex || (among && !among->has(solid.objectIndex))) continue;
    if (!solid.bounds.overlaps(shaftBounds) || outsideShaft(solid.vertices)) {
      handled.insert(handled.end(), solid.polygons.begin(), solid.polygons.end());  // wholly outside the shaft
      continue;
    }
    std::vector<ExactPoint3> corners;
    std::vector<ExactFT> heights;
    bool betweenApexAndLight = true;
    for (const Vec3& q : solid.vertices) {
      corners.push_back(toExact(q));
      heights.push_back(light.chart.plane()(corners.back()));
      betweenApexAndLight = betweenApexAndLight && CGAL::sign(heights.back()) == CGAL::POSITIVE &&
                            heights.back() < apexHeight;
      if (!betweenApexAndLight) break;
    }
    if (!betweenApexAndLight) continue;  // clipped polygon by polygon below
    handled.insert(handled.end(), solid.polygons.begin(), solid.polygons.end());
    std::vector<ExactPoint2> projected, hull;
    for (std::size_t i = 0; i < corners.size(); ++i)
      projected.push_back(light.chart.toChart(lerp(apex, corners[i], apexHeight / (apexHeight - heights[i]))));
    CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
    Polygon2 shadow = cleanConvexPolygon(hull);
    if (shadow.size() < 3) continue;
    shadows.push_back(std::move(shadow));
    occluderIds.insert(occluderIds.end(), solid.polygons.begin(), solid.polygons.end());
  }
  std::sort(handled.begin(), handled.end());
  auto done = [&](int id) { return std::binary_search(handled.begin(), handled.end(), id); };
  if (among) {
    for (int o : among->objects)
      for (int id : polygonsOfObject.at(static_cast<std::size_t>(o)))
        if (!done(id)) clipPolygon(id);
  } else {
    for (int id : nearShaft)
      if (!done(id)) clipPolygon(id);
  }

  // In an umbra one shadow often covers the whole light: nothing is
  // visible, known without the Boolean operations. Shadows are convex and
  // counter-clockwise (cleanConvexPolygon).
  auto coversLight = [&](const Polygon2& shadow) {
    for (auto v = lightPolygon.vertices_begin(); v != lightPolygon.vertices_end(); ++v)
      for (auto e = shadow.edges_begin(); e != shadow.edges_end(); ++e)
        if (CGAL::orientation(e->source(), e->target(), *v) == CGAL::RIGHT_TURN) return false;
    return true;
  };
  std::vector<PolygonWithHoles2> parts;
  if (std::none_of(shadows.begin(), shadows.end(), coversLight)) {
    PolygonSet2 visible(lightPolygon);
    if (!shadows.empty()) {
      PolygonSet2 hidden;
      hidden.join(shadows.begin(), shadows.end());
      visible.difference(hidden);
    }
    visible.polygons_with_holes(std::back_inserter(parts));
  }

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
      if (samePoint(light.chart.toChart(v.point), q)) return v.label;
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
    const std::size_t first = region.loops.size();
    addLoop(part.outer_boundary(), false);
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) addLoop(*hole, true);
    if (!among || region.loops.size() == first) continue;
    bool known = false;
    for (std::size_t i = first; i < region.loops.size() && !known; ++i) known = among->known(loopKey(region.loops[i]));
    if (!known && hiddenByOthers(apex, light.chart.lift(pointInside(part)), receiver, lightIndex, *among)) {
      region.loops.resize(first);
      ++among->hiddenParts;
    }
  }
  // Outer loops wind one way and holes the other in the chart, so the signed
  // sum is the visible solid-angle factor up to one common sign.
  for (const RegionLoop& loop : region.loops)
    factor += lambertLoopFactor(p, receiver.normal, loop.vertices);
  region.irradiance = light.radiance * std::fabs(factor);
  return region;
}

bool ReferenceIrradiance::Impl::hiddenByOthers(const ExactPoint3& p, const ExactPoint3& q,
                                               const ScenePolygon& receiver, int lightIndex,
                                               const Among& among) const {
  const PreparedLight& light = lights.at(static_cast<std::size_t>(lightIndex));
  const ExactSegment3 segment(p, q);
  Box3 bounds;
  bounds.add(toVec3(p));
  bounds.add(toVec3(q));
  const double margin = 1e-9 * (scene.size + norm(toVec3(p)));
  bounds.lo -= Vec3{margin, margin, margin};
  bounds.hi += Vec3{margin, margin, margin};
  for (const ScenePolygon& polygon : frame.polygons) {
    if (among.has(polygon.objectIndex) || polygon.id == receiver.id || light.polygonInPlane[polygon.id] ||
        !polygon.bounds.overlaps(bounds) || hidesNothingOf(polygon, receiver, scene.size))
      continue;
    for (std::size_t t = firstPiece[polygon.id]; t < firstPiece[polygon.id + 1]; ++t) {
      const OccluderPiece& piece = pieces[t];
      if (!piece.bounds.overlaps(bounds)) continue;
      const ExactPoint3 a = toExact(piece.corners[0]);
      for (std::size_t i = 1; i + 1 < piece.corners.size(); ++i)
        if (CGAL::do_intersect(segment, ExactKernel::Triangle_3(a, toExact(piece.corners[i]),
                                                                 toExact(piece.corners[i + 1]))))
          return true;
    }
  }
  return false;
}

ReferenceIrradiance::ReferenceIrradiance(const Scene& scene, const FrameGeometry& frame)
    : impl_(std::make_unique<Impl>(scene, frame)) {}

ReferenceIrradiance::~ReferenceIrradiance() = default;

VisibleRegion ReferenceIrradiance::visibleRegion(const Vec3& p, int receiverId, int lightIndex) const {
  return impl_->compute(p, receiverId, lightIndex, true);
}

VisibleRegion ReferenceIrradiance::visibleRegionAmong(
    const Vec3& p, int receiverId, int lightIndex, const std::vector<int>& objects,
    const std::function<bool(const std::string& loopKey)>& known, int& hiddenParts) const {
  const Impl::Among among{objects, known, hiddenParts};
  return impl_->compute(p, receiverId, lightIndex, true, &among);
}

double ReferenceIrradiance::irradiance(const Vec3& p, int receiverId) const {
  double total = 0.0;
  for (std::size_t i = 0; i < impl_->lights.size(); ++i)
    total += impl_->compute(p, receiverId, static_cast<int>(i), false).irradiance;
  return total;
}

}  // namespace penumbra
