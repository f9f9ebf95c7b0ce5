#pragma once
// Checks of a whole ShadowSolution shared by the meshing, incremental and
// hard-case tests: valid arrangements, finite values, mesh-vertex irradiance
// against the exact reference path, and an incremental solution against a
// full recompute of its frame (edge for edge, face for face).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "irradiance/ReferenceIrradiance.h"
#include "meshing/ShadowSolution.h"

namespace penumbra::test {

struct EdgeKey {
  ExactPoint2 a, b;
  std::vector<std::pair<int, int>> kinds;  // (event type, light), sorted
};

inline std::vector<EdgeKey> edgeKeys(const ReceiverMesh& mesh) {
  std::vector<EdgeKey> keys;
  for (const MeshEdge& edge : mesh.edges()) {
    EdgeKey key{edge.a, edge.b, {}};
    for (const EdgeSource& s : edge.sources) key.kinds.emplace_back(static_cast<int>(s.type), s.lightId);
    std::sort(key.kinds.begin(), key.kinds.end());
    keys.push_back(std::move(key));
  }
  std::sort(keys.begin(), keys.end(), [](const EdgeKey& x, const EdgeKey& y) {
    if (x.a != y.a) return CGAL::compare_xy(x.a, y.a) == CGAL::SMALLER;
    if (x.b != y.b) return CGAL::compare_xy(x.b, y.b) == CGAL::SMALLER;
    return x.kinds < y.kinds;
  });
  return keys;
}

/// The largest irradiance of any face's backprojection at its seed point.
inline double maximumIrradiance(const ShadowSolution& solution) {
  double maximum = 0.0;
  for (const SolvedFace& face : solution.faces())
    for (const VisibleRegion& aspect : face.aspects) maximum = std::max(maximum, aspect.irradiance);
  return maximum;
}

/// The incremental solution equals the one built from scratch for its frame.
inline void expectSameAsFullRecompute(const Scene& scene, const ShadowSolution& incremental,
                                      const std::string& what) {
  const ShadowSolution full(scene, incremental.frame());
  const double tolerance = 1e-9 * std::max(1.0, maximumIrradiance(full));
  const auto& meshesA = incremental.mesher().meshes();
  const auto& meshesB = full.mesher().meshes();
  ASSERT_EQ(meshesA.size(), meshesB.size());
  for (std::size_t r = 0; r < meshesA.size(); ++r) {
    ASSERT_TRUE(meshesA[r].isValid()) << what << ": receiver " << r;
    const std::vector<EdgeKey> a = edgeKeys(meshesA[r]), b = edgeKeys(meshesB[r]);
    ASSERT_EQ(a.size(), b.size()) << what << ": edge count on receiver " << r;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i].a == b[i].a && a[i].b == b[i].b) << what << ": edge " << i << " of receiver " << r;
      ASSERT_EQ(a[i].kinds, b[i].kinds) << what << ": event types of edge " << i << " of receiver " << r;
    }
    ASSERT_EQ(meshesA[r].faceCount(), meshesB[r].faceCount()) << what << ": receiver " << r;
  }
  // Every face's stored backprojection against the full one, inside and at its corners.
  std::map<std::pair<int, int>, const SolvedFace*> fullFaces;
  for (const SolvedFace& f : full.faces()) fullFaces[{f.polygonId, f.faceId}] = &f;
  std::map<std::pair<int, int>, const SolvedFace*> incrementalFaces;
  for (const SolvedFace& f : incremental.faces()) incrementalFaces[{f.polygonId, f.faceId}] = &f;
  ASSERT_EQ(incrementalFaces.size(), fullFaces.size()) << what;
  for (std::size_t r = 0; r < meshesA.size(); ++r) {
    for (const MeshFace& face : meshesA[r].faces()) {
      const auto it = incrementalFaces.find({static_cast<int>(r), face.faceId});
      ASSERT_NE(it, incrementalFaces.end()) << what << ": face without backprojection on receiver " << r;
      const int fullId = meshesB[r].locateFace(face.interiorPoint);
      ASSERT_GE(fullId, 0) << what;
      const SolvedFace& other = *fullFaces.at({static_cast<int>(r), fullId});
      std::vector<Vec3> points{toVec3(meshesA[r].chart().lift(face.interiorPoint))};
      for (const ExactPoint2& corner : face.boundary.front()) points.push_back(toVec3(meshesA[r].chart().lift(corner)));
      for (const Vec3& p : points)
        ASSERT_NEAR(incremental.faceIrradiance(*it->second, p), full.faceIrradiance(other, p), tolerance)
            << what << ": receiver " << r << " face " << face.faceId;
    }
  }
}

/// CGAL's is_valid() on every receiver arrangement.
inline void expectValidMeshes(const ShadowSolution& solution, const std::string& what) {
  const auto& meshes = solution.mesher().meshes();
  for (std::size_t r = 0; r < meshes.size(); ++r) EXPECT_TRUE(meshes[r].isValid()) << what << ": receiver " << r;
}

/// The contact (D0) edges of `mesh` as world segments: there irradiance
/// jumps, and a corner's value is the limit from inside its face, not the
/// value at the point.
inline std::vector<std::pair<Vec3, Vec3>> contactSegments(const ReceiverMesh& mesh) {
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (const MeshEdge& edge : mesh.edges())
    for (const EdgeSource& s : edge.sources)
      if (s.type == EventType::Contact) {
        segments.emplace_back(toVec3(mesh.chart().lift(edge.a)), toVec3(mesh.chart().lift(edge.b)));
        break;
      }
  return segments;
}

inline bool onSegment(const std::vector<std::pair<Vec3, Vec3>>& segments, const Vec3& p, double slack) {
  for (const auto& [a, b] : segments) {
    const Vec3 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    if (norm(a + ab * t - p) <= slack) return true;
  }
  return false;
}

struct ReferenceComparison {
  int corners = 0;          ///< lit-triangle corners compared with the reference at the point
  int contactCorners = 0;   ///< corners on contact edges (compared through their faces instead)
  int faces = 0;            ///< faces compared at their interior point
  double maximum = 0.0;     ///< the frame's maximum irradiance (of the reference at the corners)
};

/// Every lit-triangle corner finite and equal to the reference irradiance at
/// the point to `relativeTolerance` of the frame's maximum; corners on contact
/// edges, whose value is a one-sided limit, are checked through their face:
/// every face's backprojection at its interior point against the reference.
inline ReferenceComparison expectIrradianceMatchesReference(const Scene& scene, const ShadowSolution& solution,
                                                            double relativeTolerance, const std::string& what) {
  ReferenceComparison c;
  const ReferenceIrradiance reference(scene, solution.frame());
  const auto& meshes = solution.mesher().meshes();
  const std::vector<LitTriangle> triangles = solution.litTriangles();
  std::vector<std::vector<std::pair<Vec3, Vec3>>> contacts;
  for (const ReceiverMesh& mesh : meshes) contacts.push_back(contactSegments(mesh));
  struct Corner {
    Vec3 p;
    int polygonId;
    double value;
  };
  std::vector<Corner> corners;
  for (const LitTriangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(std::isfinite(t.irradiance[k])) << what << ": polygon " << t.polygonId << " at " << t.corners[k];
      if (onSegment(contacts[static_cast<std::size_t>(t.polygonId)], t.corners[k], 1e-12 * scene.size)) {
        ++c.contactCorners;
        continue;
      }
      corners.push_back({t.corners[k], t.polygonId, t.irradiance[k]});
    }
  std::vector<double> exact;
  exact.reserve(corners.size());
  for (const Corner& corner : corners) {
    exact.push_back(reference.irradiance(corner.p, corner.polygonId));
    c.maximum = std::max(c.maximum, exact.back());
  }
  c.maximum = std::max(c.maximum, maximumIrradiance(solution));
  const double tolerance = relativeTolerance * c.maximum;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    ++c.corners;
    EXPECT_NEAR(corners[i].value, exact[i], tolerance)
        << what << ": polygon " << corners[i].polygonId << " at " << corners[i].p;
  }
  std::map<std::pair<int, int>, const SolvedFace*> solved;
  for (const SolvedFace& f : solution.faces()) solved[{f.polygonId, f.faceId}] = &f;
  for (std::size_t r = 0; r < meshes.size(); ++r)
    for (const MeshFace& face : meshes[r].faces()) {
      const auto it = solved.find({static_cast<int>(r), face.faceId});
      EXPECT_NE(it, solved.end()) << what << ": receiver " << r << " face " << face.faceId << " not solved";
      if (it == solved.end()) continue;
      const Vec3 p = toVec3(meshes[r].chart().lift(face.interiorPoint));
      const double value = solution.faceIrradiance(*it->second, p);
      ++c.faces;
      EXPECT_TRUE(std::isfinite(value)) << what << ": receiver " << r << " face " << face.faceId;
      EXPECT_NEAR(value, reference.irradiance(p, static_cast<int>(r)), tolerance)
          << what << ": receiver " << r << " face " << face.faceId << " at " << p;
    }
  return c;
}

}  // namespace penumbra::test
