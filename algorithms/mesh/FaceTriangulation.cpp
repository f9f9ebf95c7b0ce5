#include "mesh/FaceTriangulation.h"

#include <list>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

namespace penumbra {

namespace {

struct FaceInfo {
  int nesting = -1;  ///< constraint crossings from the outside; -1 unvisited
  bool inDomain() const { return nesting % 2 == 1; }
};

using Vb = CGAL::Triangulation_vertex_base_2<ExactKernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, ExactKernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<ExactKernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Face boundaries never cross, but a Steiner point may fall on one:
// exact intersections keep every construction exact either way.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<ExactKernel, Tds, CGAL::Exact_intersections_tag>;

/// Floods the region of `start` without crossing constraints, collecting the
/// constrained edges met on the way (CGAL's polygon_triangulation example).
void markRegion(Cdt& cdt, Cdt::Face_handle start, int nesting,
                std::list<Cdt::Edge>& border) {
  if (start->info().nesting != -1) return;
  std::list<Cdt::Face_handle> queue{start};
  while (!queue.empty()) {
    const Cdt::Face_handle f = queue.front();
    queue.pop_front();
    if (f->info().nesting != -1) continue;
    f->info().nesting = nesting;
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle n = f->neighbor(i);
      if (n->info().nesting != -1) continue;
      if (cdt.is_constrained(Cdt::Edge(f, i)))
        border.emplace_back(f, i);
      else
        queue.push_back(n);
    }
  }
}

/// Nesting level of every triangle: 0 outside the outer loop, 1 in the
/// face, 2 in its holes. A dangling edge does not separate its two sides
/// (the flood goes round its free end), so they keep the face's level.
void markDomains(Cdt& cdt) {
  std::list<Cdt::Edge> border;
  markRegion(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    const Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) markRegion(cdt, n, e.first->info().nesting + 1, border);
  }
}

}  // namespace

std::vector<MeshTriangle> triangulateFace(const MeshFace& face,
                                          const std::vector<ExactPoint2>& steinerPoints) {
  Cdt cdt;
  for (const std::vector<ExactPoint2>& loop : face.boundary) {
    if (loop.empty()) continue;
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(loop.size());
    Cdt::Face_handle hint;
    for (const ExactPoint2& p : loop) {
      handles.push_back(cdt.insert(p, hint));
      hint = handles.back()->face();
    }
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const Cdt::Vertex_handle u = handles[i], v = handles[(i + 1) % handles.size()];
      if (u != v) cdt.insert_constraint(u, v);
    }
  }
  for (const ExactPoint2& p : steinerPoints) cdt.insert(p);
  markDomains(cdt);

  std::vector<MeshTriangle> triangles;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->info().inDomain()) continue;
    triangles.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point(),
                         face.faceId});
  }
  return triangles;
}

std::vector<MeshTriangle> triangulate(const ReceiverMesh& mesh) { return triangulate(mesh, {}); }

std::vector<MeshTriangle> triangulate(const ReceiverMesh& mesh,
                                      const std::map<int, std::vector<ExactPoint2>>& steinerPoints) {
  static const std::vector<ExactPoint2> none;
  std::vector<MeshTriangle> triangles;
  for (const MeshFace& face : mesh.faces(FaceDetail::BoundaryOnly)) {
    const auto extra = steinerPoints.find(face.faceId);
    const std::vector<MeshTriangle> own =
        triangulateFace(face, extra == steinerPoints.end() ? none : extra->second);
    triangles.insert(triangles.end(), own.begin(), own.end());
  }
  return triangles;
}

}  // namespace penumbra
