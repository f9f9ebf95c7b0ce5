#include "events/Tangency.h"

#include <algorithm>

#include "geometry/Kernel.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

using Point3 = FilteredKernel::Point_3;

/// A vertex of the polygon strictly on the interior side of its edge i in
/// the polygon's plane (left of v_i → v_{i+1} seen along the normal), or
/// none for a degenerate polygon.
const Vec3* interiorSideVertex(const ScenePolygon& polygon, int i) {
  const int n = static_cast<int>(polygon.vertices.size());
  const int axis = dominantAxis(polygon.normal);
  const auto a = dropAxis(polygon.vertices[i], axis), b = dropAxis(polygon.vertices[(i + 1) % n], axis);
  const CGAL::Orientation interior = polygon.normal[axis] > 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
  for (int k = 0; k < n; ++k)
    if (CGAL::orientation(a, b, dropAxis(polygon.vertices[k], axis)) == interior) return &polygon.vertices[k];
  return nullptr;
}

int cornerIndex(const SceneTopology& topology, int polygonId, int vertex) {
  for (int i = 0; i < topology.polygonSize(polygonId); ++i)
    if (topology.polygonVertex(polygonId, i) == vertex) return i;
  return -1;
}

}  // namespace

bool planeTangentAtEdge(const SceneTopology& topology, const FrameGeometry& frame, int edge,
                        const ExactPoint3& eye) {
  const TopologyEdge& e = topology.edges()[edge];
  const ExactPoint3 a = toExact(topology.vertices()[e.v0].position), b = toExact(topology.vertices()[e.v1].position);
  CGAL::Orientation side = CGAL::COPLANAR;
  for (int polygonId : e.polygons) {
    const ScenePolygon& polygon = frame.polygons[polygonId];
    int index = -1;
    for (int i = 0; i < topology.polygonSize(polygonId) && index < 0; ++i)
      if (topology.polygonEdge(polygonId, i) == edge) index = i;
    if (index < 0) return false;
    const Vec3* w = interiorSideVertex(polygon, index);
    if (!w) return false;
    const CGAL::Orientation s = CGAL::orientation(eye, a, b, toExact(*w));
    if (s == CGAL::COPLANAR) return false;  // the face is edge-on to the eye
    if (side != CGAL::COPLANAR && s != side) return false;
    side = s;
  }
  return side != CGAL::COPLANAR;
}

bool planeTangentAtEdge(const SceneTopology& topology, const FrameGeometry& frame, int edge, const Vec3& eye) {
  return planeTangentAtEdge(topology, frame, edge, toExact(eye));
}

bool isOutlineVertex(const SceneTopology& topology, const FrameGeometry& frame, int vertex,
                     const ExactPoint3& eye) {
  for (int edge : topology.vertices()[vertex].edges)
    if (planeTangentAtEdge(topology, frame, edge, eye)) return true;
  return false;
}

std::vector<ExactFT> outlineChanges(const SceneTopology& topology, const FrameGeometry& frame, int vertex,
                                    const ExactPoint3& a, const ExactPoint3& b) {
  std::vector<ExactFT> ts;
  for (int polygonId : topology.vertices()[vertex].polygons) {
    const ScenePolygon& polygon = frame.polygons[polygonId];
    const int n = static_cast<int>(polygon.vertices.size());
    const int i = cornerIndex(topology, polygonId, vertex);
    if (i < 0) continue;
    // The corner's own triangle: its plane holds the face near the vertex.
    const ExactPlane3 plane(toExact(polygon.vertices[(i + n - 1) % n]), toExact(polygon.vertices[i]),
                            toExact(polygon.vertices[(i + 1) % n]));
    if (plane.is_degenerate()) continue;
    const ExactFT fa = plane.a() * a.x() + plane.b() * a.y() + plane.c() * a.z() + plane.d();
    const ExactFT fb = plane.a() * b.x() + plane.b() * b.y() + plane.c() * b.z() + plane.d();
    if (CGAL::sign(fa) * CGAL::sign(fb) != CGAL::NEGATIVE) continue;
    ts.push_back(fa / (fa - fb));
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

}  // namespace penumbra
