#pragma once
// The welded polyhedral topology of every object of one frame: which polygons
// share a vertex or an edge. Event enumeration needs it to find silhouette
// edges (only they generate EV and EEE surfaces) and the faces beside an
// occluder edge (maximal-wedge test). Vertices weld only when their world
// coordinates are exactly equal and only within one object: objects in
// contact stay apart, as the scene contract makes them separate occluders.

#include <CGAL/enum.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <vector>

#include "geometry/Vec3.h"
#include "scene/Scene.h"

namespace penumbra {

struct TopologyVertex {
  Vec3 position;
  int object = 0;
  std::vector<int> edges;     ///< global edge ids, ascending
  std::vector<int> polygons;  ///< PolygonIds, ascending
};

struct TopologyEdge {
  int v0 = -1, v1 = -1;  ///< global vertex ids
  int object = 0;
  /// PolygonIds, ascending: 1 for a boundary edge, 2 for an interior one; never 0.
  std::vector<int> polygons;
};

/// OpenMesh with double points: the default float points would lose the
/// world coordinates that welding compares exactly.
struct TopologyMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using TopologyMesh = OpenMesh::PolyMesh_ArrayKernelT<TopologyMeshTraits>;

class SceneTopology {
 public:
  /// One OpenMesh per object. `frame` must be `scene.frame(k)` for some k
  /// (polygons indexed by PolygonId); throws std::invalid_argument otherwise
  /// or for a polygon with fewer than 3 vertices. A polygon that cannot be
  /// welded manifoldly (a third face on an edge, an orientation clash, a
  /// repeated vertex) is added with its own copies of the offending vertices:
  /// its edges become boundary edges, which only makes silhouettes
  /// conservative.
  SceneTopology(const Scene& scene, const FrameGeometry& frame);

  const std::vector<TopologyVertex>& vertices() const { return vertices_; }
  const std::vector<TopologyEdge>& edges() const { return edges_; }
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  int objectCount() const { return static_cast<int>(objects_.size()); }

  int polygonSize(int polygonId) const;
  /// Global id of vertex i of the polygon (its i-th vertex in the frame).
  int polygonVertex(int polygonId, int i) const;
  /// Global id of the edge from vertex i to vertex i+1 (cyclically).
  int polygonEdge(int polygonId, int i) const;
  /// False when the polygon fell back to duplicated vertices.
  bool polygonWelded(int polygonId) const;
  const std::vector<int>& objectPolygons(int object) const;
  /// Ids of an object are contiguous: [first, first + count).
  int objectFirstVertex(int object) const;
  int objectFirstEdge(int object) const;
  const TopologyMesh& objectMesh(int object) const;
  /// The global ids of an OpenMesh element of `object`'s mesh.
  int globalVertex(int object, TopologyMesh::VertexHandle v) const;
  int globalEdge(int object, TopologyMesh::EdgeHandle e) const;

  /// The side of the plane of `polygonId` (one of the edge's polygons) on
  /// which `eye` lies, decided exactly from the edge's endpoints and the
  /// polygon vertex farthest from the edge, in the polygon's winding:
  /// POSITIVE = front side.
  CGAL::Orientation faceOrientation(int edge, int polygonId, const Vec3& eye) const;
  /// True for a boundary edge, or when exactly one of its two faces is front
  /// facing seen from `eye` (the other back facing or edge-on).
  bool isSilhouette(int edge, const Vec3& eye) const;
  /// True when the edge is a silhouette from at least one of `eyes` (e.g. the
  /// vertices of a light). False does not rule out a point between them.
  bool isSilhouetteFromAny(int edge, const std::vector<Vec3>& eyes) const;

  /// A dynamic object's new pose: poses keep connectivity, so only positions
  /// change and every id stays. Returns how many polygon corners disagree
  /// with the position their welded vertex took (the first corner's): 0 for
  /// a rigid or scaled pose; otherwise the welding no longer holds exactly
  /// and the caller should rebuild. Throws std::invalid_argument when the
  /// object's polygon structure differs from the one built.
  int updatePositions(int object, const FrameGeometry& frame);

 private:
  struct ObjectTopology {
    TopologyMesh mesh;
    int firstVertex = 0;
    int firstEdge = 0;
    std::vector<int> polygons;
  };

  void buildObject(int object, const FrameGeometry& frame);
  int cornerIndex(int polygonId, int i) const;

  std::vector<ObjectTopology> objects_;
  std::vector<TopologyVertex> vertices_;
  std::vector<TopologyEdge> edges_;
  // Polygon corners, flattened: corners of polygon p are
  // [cornerBegin_[p], cornerBegin_[p + 1]).
  std::vector<int> cornerBegin_;
  std::vector<int> cornerVertex_;
  std::vector<int> cornerEdge_;
  std::vector<char> welded_;
};

}  // namespace penumbra
