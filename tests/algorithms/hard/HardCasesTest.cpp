// The hard cases of data/hard/ (issue 8, item 1): degenerate and extreme
// configurations on which every receiver arrangement must stay valid
// (CGAL is_valid()), every value finite and equal to the exact reference
// path, and every incremental frame equal to a full recompute.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "SolutionChecks.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

// Mesh-vertex irradiance against the reference, relative to the frame's maximum.
constexpr double kRelativeTolerance = 1e-9;

Scene loadHardScene(const std::string& name) {
  const std::string path = std::string(PENUMBRA_SOURCE_DATA_DIR) + "/hard/" + name + ".scene.json";
  const MeshFileReader noMeshes = [](const std::string& mesh, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(mesh + ": the hard cases have inline polygons only");
  };
  return loadScene(path, noMeshes).scene;
}

/// Full solution of frame 0, then every later frame by the incremental
/// update; each frame valid, exact against the reference and, when
/// incremental, equal to a full recompute.
void expectStableThroughEveryFrame(const Scene& scene, const std::string& name) {
  ShadowSolution solution(scene, scene.frame(0));
  for (int k = 0; k < scene.frameCount(); ++k) {
    const std::string what = name + " frame " + std::to_string(k);
    if (k > 0) {
      const UpdateReport& report = solution.update(scene.frame(k));
      EXPECT_TRUE(report.incremental) << what << ": " << report.reason;
      EXPECT_EQ(report.piecesOutsideVolume, 0) << what;
      test::expectSameAsFullRecompute(scene, solution, what);
    }
    test::expectValidMeshes(solution, what);
    const test::ReferenceComparison c =
        test::expectIrradianceMatchesReference(scene, solution, kRelativeTolerance, what);
    EXPECT_GT(c.corners, 0) << what;
    EXPECT_GT(c.maximum, 0.0) << what;
  }
}

class HardCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HardCase, ValidFiniteExactAndIncrementalEqualsFull) {
  expectStableThroughEveryFrame(loadHardScene(GetParam()), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    HardScenes, HardCase,
    ::testing::Values("collinear-light-edge", "vertex-in-light-plane", "face-coplanar-with-light",
                      "shared-edge-and-vertex", "contact-on-receiver", "interpenetrating",
                      "dynamic-through-static", "sliver-polygons", "nearly-parallel-edges",
                      "four-events-one-point", "receiver-perpendicular-to-light", "light-below-horizon",
                      "two-boxes", "room-1mm", "room-1km", "translated-1e6", "box-stack"),
    [](const ::testing::TestParamInfo<std::string>& info) {
      std::string name = info.param;
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

// --- What makes each case the case it claims to be --------------------------

int surfacesOfType(const ShadowSolution& solution, EventType type) {
  return solution.mesher().stats().surfacesByType[static_cast<std::size_t>(type)];
}

TEST(HardCaseFeatures, PolygonsInTheLightPlaneDoNotOcclude) {
  // Removing the square that lies in the light's plane (overlapping the
  // light) changes no floor value.
  const Scene scene = loadHardScene("face-coplanar-with-light");
  Scene without = scene;
  ASSERT_EQ(without.objects.back().name, "square-in-light-plane");
  without.objects.pop_back();
  without.size = without.computeSize();
  const ShadowSolution with(scene, scene.frame(0)), withoutSquare(without, without.frame(0));
  const double maximum = test::maximumIrradiance(withoutSquare);
  for (double x : {-1.5, -0.9, -0.6, -0.3, 0.0, 0.4, 1.0})
    for (double y : {-0.7, 0.0, 0.35}) {
      const Vec3 p{x, y, 0.0};
      EXPECT_NEAR(with.irradiance(p, 0), withoutSquare.irradiance(p, 0), kRelativeTolerance * maximum) << p;
    }
}

TEST(HardCaseFeatures, ContactsMakeContactEdges) {
  for (const char* name : {"contact-on-receiver", "box-stack", "two-boxes"}) {
    const Scene scene = loadHardScene(name);
    const ShadowSolution solution(scene, scene.frame(0));
    EXPECT_GT(solution.mesher().stats().contactEdges, 0) << name;
  }
}

TEST(HardCaseFeatures, NearlyParallelEdgesAndStacksMakeEeeSurfaces) {
  for (const char* name : {"nearly-parallel-edges", "box-stack"}) {
    const Scene scene = loadHardScene(name);
    const ShadowSolution solution(scene, scene.frame(0));
    EXPECT_GT(surfacesOfType(solution, EventType::EeeLightEdge), 0) << name;
  }
}

TEST(HardCaseFeatures, FourOrMoreEdgesMeetAtOneFloorPoint) {
  const Scene scene = loadHardScene("four-events-one-point");
  const ShadowSolution solution(scene, scene.frame(0));
  const ReceiverMesh& floor = solution.mesher().mesh(0);
  std::map<std::pair<double, double>, int> degree;  // by the lifted point: exact points compare slowly
  for (const MeshEdge& edge : floor.edges()) {
    if (edge.sources.front().type == EventType::PolygonBoundary) continue;
    for (const ExactPoint2& end : {edge.a, edge.b}) {
      const Vec3 p = toVec3(floor.chart().lift(end));
      ++degree[{p.x, p.y}];
    }
  }
  int highest = 0;
  for (const auto& [point, count] : degree) highest = std::max(highest, count);
  EXPECT_GE(highest, 4);
}

TEST(HardCaseFeatures, ScaledAndTranslatedRoomsHaveTheSameMesh) {
  // Irradiance is invariant under scaling and translation (it depends on
  // angles only), and so is the mesh's combinatorics.
  const Scene base = loadHardScene("two-boxes");
  const ShadowSolution reference(base, base.frame(0));
  const double maximum = test::maximumIrradiance(reference);
  for (const char* name : {"room-1mm", "room-1km", "translated-1e6"}) {
    const Scene scene = loadHardScene(name);
    const ShadowSolution solution(scene, scene.frame(0));
    EXPECT_EQ(solution.mesher().stats().surfacesByType, reference.mesher().stats().surfacesByType) << name;
    ASSERT_EQ(solution.mesher().meshes().size(), reference.mesher().meshes().size()) << name;
    for (std::size_t r = 0; r < reference.mesher().meshes().size(); ++r) {
      EXPECT_EQ(solution.mesher().meshes()[r].faceCount(), reference.mesher().meshes()[r].faceCount())
          << name << " receiver " << r;
      EXPECT_EQ(solution.mesher().meshes()[r].edgeCount(), reference.mesher().meshes()[r].edgeCount())
          << name << " receiver " << r;
    }
    EXPECT_NEAR(test::maximumIrradiance(solution), maximum, kRelativeTolerance * maximum) << name;
  }
}

}  // namespace
}  // namespace penumbra
