#pragma once
// Comparing two receiver meshes edge for edge (exact coordinates, event
// types, lights) and two solutions face for face (irradiance at each face's
// interior point and corners). The same checks IncrementalUpdateTest makes,
// shared for the scene-analysis tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "MeshEdgeKeys.h"
#include "meshing/ShadowSolution.h"

namespace penumbra::test {

/// Whether the mesh holds only its polygon's boundary (event type 0).
inline bool boundaryOnly(const ReceiverMesh& mesh) {
  for (const MeshEdge& edge : mesh.edges())
    for (const EdgeSource& s : edge.sources)
      if (s.type != EventType::PolygonBoundary) return false;
  return true;
}

/// The same edges, exactly, with the same event types and lights.
inline void expectSameEdges(const ReceiverMesh& a, const ReceiverMesh& b, const std::string& what) {
  const std::vector<EdgeKey> ka = edgeKeys(a), kb = edgeKeys(b);
  ASSERT_EQ(ka.size(), kb.size()) << what << ": edge count";
  for (std::size_t i = 0; i < ka.size(); ++i) {
    ASSERT_TRUE(ka[i].a == kb[i].a && ka[i].b == kb[i].b) << what << ": edge " << i;
    ASSERT_EQ(ka[i].kinds, kb[i].kinds) << what << ": event types of edge " << i;
  }
  ASSERT_EQ(a.faceCount(), b.faceCount()) << what;
}

/// Irradiance of every face of `a` (on the receivers `which` accepts) at its
/// interior point and its corners equals `b`'s face there, to 1e-9 of the maximum.
template <class Which>
void expectSameIrradiance(const ShadowSolution& a, const ShadowSolution& b, Which which, const std::string& what) {
  const double tolerance = 1e-9 * std::max(1.0, maximumIrradiance(b));
  std::map<std::pair<int, int>, const SolvedFace*> facesA, facesB;
  for (const SolvedFace& f : a.faces()) facesA[{f.polygonId, f.faceId}] = &f;
  for (const SolvedFace& f : b.faces()) facesB[{f.polygonId, f.faceId}] = &f;
  const auto& meshesA = a.mesher().meshes();
  const auto& meshesB = b.mesher().meshes();
  for (std::size_t r = 0; r < meshesA.size(); ++r) {
    if (!which(static_cast<int>(r))) continue;
    for (const MeshFace& face : meshesA[r].faces()) {
      const SolvedFace& fa = *facesA.at({static_cast<int>(r), face.faceId});
      const int idB = meshesB[r].locateFace(face.interiorPoint);
      ASSERT_GE(idB, 0) << what;
      const SolvedFace& fb = *facesB.at({static_cast<int>(r), idB});
      std::vector<Vec3> points{toVec3(meshesA[r].chart().lift(face.interiorPoint))};
      for (const ExactPoint2& corner : face.boundary.front()) points.push_back(toVec3(meshesA[r].chart().lift(corner)));
      for (const Vec3& p : points)
        ASSERT_NEAR(a.faceIrradiance(fa, p), b.faceIrradiance(fb, p), tolerance)
            << what << ": receiver " << r << " face " << face.faceId;
    }
  }
}

}  // namespace penumbra::test
