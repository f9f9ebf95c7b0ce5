#pragma once
// Triangles of every face of a receiver mesh, from an exact constrained
// Delaunay triangulation of the face's boundary: the union of a face's
// triangles is the face, and no triangle crosses a mesh edge.

#include <map>
#include <vector>

#include "geometry/Kernel.h"
#include "mesh/ReceiverMesh.h"

namespace penumbra {

/// A triangle of face `faceId`, counter-clockwise in the mesh's chart.
struct MeshTriangle {
  ExactPoint2 a, b, c;
  int faceId = -1;
};

/// Triangles of all faces, grouped by face in ascending face id.
std::vector<MeshTriangle> triangulate(const ReceiverMesh& mesh);

/// Same, with extra vertices inside some faces (refinement). A point
/// strictly inside its face becomes a triangle vertex; one on the face's
/// boundary splits that edge in this face's triangles only (a T-junction
/// with the neighbour); one outside the face changes nothing inside it.
std::vector<MeshTriangle> triangulate(const ReceiverMesh& mesh,
                                      const std::map<int, std::vector<ExactPoint2>>& steinerPoints);

/// The triangles of one face given by its boundary loops (as MeshFace).
std::vector<MeshTriangle> triangulateFace(const MeshFace& face,
                                          const std::vector<ExactPoint2>& steinerPoints = {});

}  // namespace penumbra
