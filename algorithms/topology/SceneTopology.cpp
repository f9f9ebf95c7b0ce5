#include "topology/SceneTopology.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "geometry/Kernel.h"

namespace penumbra {
namespace {

using VertexHandle = TopologyMesh::VertexHandle;

// Exact-equality key of a position. Adding 0.0 turns -0.0 into +0.0, so
// the bit patterns agree exactly when operator== does (NaN aside, which
// validation refuses).
struct PositionKey {
  std::uint64_t bits[3];
  bool operator==(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};

PositionKey keyOf(const Vec3& p) {
  PositionKey key;
  for (int i = 0; i < 3; ++i) {
    const double c = p[i] + 0.0;
    std::memcpy(&key.bits[i], &c, sizeof c);
  }
  return key;
}

struct PositionKeyHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = k.bits[0] * 0x9E3779B97F4A7C15ull;
    h ^= (k.bits[1] + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
    h ^= (k.bits[2] + 0x8CB92BA72F3D8DD7ull + (h << 6) + (h >> 2));
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

OpenMesh::Vec3d toPoint(const Vec3& p) { return {p.x, p.y, p.z}; }

// OpenMesh reports every refused face on its error stream; a refusal is an
// expected outcome here (we fall back), so it is silenced while building.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : wasEnabled_(omerr().is_enabled()) { omerr().disable(); }
  ~QuietOpenMesh() {
    if (wasEnabled_) omerr().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool wasEnabled_;
};

}  // namespace

SceneTopology::SceneTopology(const Scene& scene, const FrameGeometry& frame) {
  const int polygonCount = static_cast<int>(frame.polygons.size());
  if (polygonCount != scene.polygonCount())
    throw std::invalid_argument("SceneTopology: the frame has " + std::to_string(polygonCount) +
                                " polygons, the scene " + std::to_string(scene.polygonCount()));
  objects_.resize(scene.objects.size());
  cornerBegin_.assign(static_cast<std::size_t>(polygonCount) + 1, 0);
  welded_.assign(static_cast<std::size_t>(polygonCount), 1);
  for (int p = 0; p < polygonCount; ++p) {
    const ScenePolygon& polygon = frame.polygons[p];
    if (polygon.id != p || polygon.objectIndex < 0 ||
        polygon.objectIndex >= static_cast<int>(objects_.size()))
      throw std::invalid_argument("SceneTopology: polygon " + std::to_string(p) +
                                  " has a wrong id or object");
    if (polygon.vertices.size() < 3)
      throw std::invalid_argument("SceneTopology: polygon " + std::to_string(p) +
                                  " has fewer than 3 vertices");
    objects_[polygon.objectIndex].polygons.push_back(p);
    cornerBegin_[p + 1] = cornerBegin_[p] + static_cast<int>(polygon.vertices.size());
  }
  cornerVertex_.assign(static_cast<std::size_t>(cornerBegin_.back()), -1);
  cornerEdge_.assign(static_cast<std::size_t>(cornerBegin_.back()), -1);
  vertices_.reserve(cornerVertex_.size());
  edges_.reserve(cornerVertex_.size());

  const QuietOpenMesh quiet;
  for (int o = 0; o < objectCount(); ++o) buildObject(o, frame);
  for (int e = 0; e < edgeCount(); ++e) {
    vertices_[edges_[e].v0].edges.push_back(e);
    vertices_[edges_[e].v1].edges.push_back(e);
  }
}

void SceneTopology::buildObject(int object, const FrameGeometry& frame) {
  ObjectTopology& topology = objects_[object];
  TopologyMesh& mesh = topology.mesh;
  topology.firstVertex = vertexCount();
  topology.firstEdge = edgeCount();

  auto newVertex = [&](const Vec3& position) {
    const VertexHandle v = mesh.add_vertex(toPoint(position));
    vertices_.push_back({position, object, {}, {}});
    return v;
  };

  std::unordered_map<PositionKey, VertexHandle, PositionKeyHash> welding;
  std::size_t corners = 0;
  for (int p : topology.polygons) corners += frame.polygons[p].vertices.size();
  welding.reserve(corners);

  std::vector<VertexHandle> handles;
  for (int p : topology.polygons) {
    const std::vector<Vec3>& points = frame.polygons[p].vertices;
    const std::size_t n = points.size();
    handles.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      auto [it, inserted] = welding.try_emplace(keyOf(points[i]));
      if (inserted) it->second = newVertex(points[i]);
      handles[i] = it->second;
    }
    // A repeated vertex would make OpenMesh build a face that visits a vertex
    // twice; such a polygon takes the fallback directly.
    bool distinct = true;
    for (std::size_t i = 0; i < n && distinct; ++i)
      for (std::size_t j = i + 1; j < n && distinct; ++j) distinct = handles[i] != handles[j];
    TopologyMesh::FaceHandle face;
    if (distinct) face = mesh.add_face(handles);
    if (!face.is_valid()) {
      // Copies of the vertices already in use (or repeated) make the face
      // isolated along them, which OpenMesh always accepts.
      welded_[p] = 0;
      for (std::size_t i = 0; i < n; ++i) {
        bool repeated = false;
        for (std::size_t j = 0; j < i; ++j) repeated = repeated || handles[j] == handles[i];
        if (repeated || !mesh.is_isolated(handles[i])) handles[i] = newVertex(points[i]);
      }
      face = mesh.add_face(handles);
      if (!face.is_valid())
        throw std::logic_error("SceneTopology: OpenMesh refused an isolated face");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const int corner = cornerBegin_[p] + static_cast<int>(i);
      const int v = topology.firstVertex + handles[i].idx();
      cornerVertex_[corner] = v;
      vertices_[v].polygons.push_back(p);
      const auto halfedge = mesh.find_halfedge(handles[i], handles[(i + 1) % n]);
      cornerEdge_[corner] = topology.firstEdge + mesh.edge_handle(halfedge).idx();
    }
  }

  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    edges_.push_back({topology.firstVertex + mesh.from_vertex_handle(h).idx(),
                      topology.firstVertex + mesh.to_vertex_handle(h).idx(), object, {}});
  }
  for (int p : topology.polygons)
    for (int c = cornerBegin_[p]; c < cornerBegin_[p + 1]; ++c)
      edges_[cornerEdge_[c]].polygons.push_back(p);
}

int SceneTopology::cornerIndex(int polygonId, int i) const {
  const int n = polygonSize(polygonId);
  if (i < 0 || i >= n)
    throw std::out_of_range("SceneTopology: vertex " + std::to_string(i) + " of polygon " +
                            std::to_string(polygonId));
  return cornerBegin_[polygonId] + i;
}

int SceneTopology::polygonSize(int polygonId) const {
  if (polygonId < 0 || polygonId + 1 >= static_cast<int>(cornerBegin_.size()))
    throw std::out_of_range("SceneTopology: no polygon " + std::to_string(polygonId));
  return cornerBegin_[polygonId + 1] - cornerBegin_[polygonId];
}

int SceneTopology::polygonVertex(int polygonId, int i) const {
  return cornerVertex_[cornerIndex(polygonId, i)];
}

int SceneTopology::polygonEdge(int polygonId, int i) const {
  return cornerEdge_[cornerIndex(polygonId, i)];
}

bool SceneTopology::polygonWelded(int polygonId) const {
  polygonSize(polygonId);  // range check
  return welded_[polygonId] != 0;
}

const std::vector<int>& SceneTopology::objectPolygons(int object) const {
  return objects_.at(object).polygons;
}
int SceneTopology::objectFirstVertex(int object) const { return objects_.at(object).firstVertex; }
int SceneTopology::objectFirstEdge(int object) const { return objects_.at(object).firstEdge; }
const TopologyMesh& SceneTopology::objectMesh(int object) const { return objects_.at(object).mesh; }
int SceneTopology::globalVertex(int object, TopologyMesh::VertexHandle v) const {
  return objects_.at(object).firstVertex + v.idx();
}
int SceneTopology::globalEdge(int object, TopologyMesh::EdgeHandle e) const {
  return objects_.at(object).firstEdge + e.idx();
}

CGAL::Orientation SceneTopology::faceOrientation(int edge, int polygonId, const Vec3& eye) const {
  const int n = polygonSize(polygonId);
  const int first = cornerBegin_[polygonId];
  int i = 0;
  while (i < n && cornerEdge_[first + i] != edge) ++i;
  if (i == n)
    throw std::invalid_argument("SceneTopology: edge " + std::to_string(edge) +
                                " is not an edge of polygon " + std::to_string(polygonId));
  const Vec3& a = vertices_[cornerVertex_[first + i]].position;
  const Vec3& b = vertices_[cornerVertex_[first + (i + 1) % n]].position;
  // The farthest vertex from the edge spans the best-conditioned plane; the
  // choice is a heuristic, the predicate on it is exact.
  const Vec3 direction = b - a;
  int apex = (i + 2) % n;
  double best = -1;
  for (int k = 0; k < n; ++k) {
    if (k == i || k == (i + 1) % n) continue;
    const Vec3 c = cross(direction, vertices_[cornerVertex_[first + k]].position - a);
    if (dot(c, c) > best) { best = dot(c, c); apex = k; }
  }
  const Vec3& c = vertices_[cornerVertex_[first + apex]].position;
  return CGAL::orientation(toFiltered(a), toFiltered(b), toFiltered(c), toFiltered(eye));
}

bool SceneTopology::isSilhouette(int edge, const Vec3& eye) const {
  const TopologyEdge& e = edges_.at(edge);
  if (e.polygons.size() < 2) return true;
  const bool front0 = faceOrientation(edge, e.polygons[0], eye) == CGAL::POSITIVE;
  const bool front1 = faceOrientation(edge, e.polygons[1], eye) == CGAL::POSITIVE;
  return front0 != front1;
}

bool SceneTopology::isSilhouetteFromAny(int edge, const std::vector<Vec3>& eyes) const {
  for (const Vec3& eye : eyes)
    if (isSilhouette(edge, eye)) return true;
  return false;
}

int SceneTopology::updatePositions(int object, const FrameGeometry& frame) {
  ObjectTopology& topology = objects_.at(object);
  for (int p : topology.polygons)
    if (p >= static_cast<int>(frame.polygons.size()) ||
        frame.polygons[p].vertices.size() != static_cast<std::size_t>(polygonSize(p)))
      throw std::invalid_argument("SceneTopology::updatePositions: polygon " + std::to_string(p) +
                                  " of object " + std::to_string(object) + " changed structure");
  const int count = static_cast<int>(topology.mesh.n_vertices());
  std::vector<char> placed(static_cast<std::size_t>(count), 0);
  int disagreements = 0;
  for (int p : topology.polygons) {
    const std::vector<Vec3>& points = frame.polygons[p].vertices;
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const int v = cornerVertex_[cornerBegin_[p] + i];
      const int local = v - topology.firstVertex;
      if (!placed[local]) {
        placed[local] = 1;
        vertices_[v].position = points[i];
        topology.mesh.set_point(VertexHandle(local), toPoint(points[i]));
      } else if (vertices_[v].position != points[i]) {
        ++disagreements;
      }
    }
  }
  return disagreements;
}

}  // namespace penumbra
