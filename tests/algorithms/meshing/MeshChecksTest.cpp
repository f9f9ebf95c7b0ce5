// The checks of meshing/MeshChecks.h (penumbra-batch check) can fail: a mesh
// without its events holds several aspects in one face, and the complete
// mesh holds one; the chord band leaves nothing out where no EEE edge is.

#include <gtest/gtest.h>

#include "SceneBuilders.h"
#include "meshing/DiscontinuityMesher.h"
#include "meshing/MeshChecks.h"
#include "meshing/ShadowSolution.h"

namespace penumbra {
namespace {

// The square occluder turned 30° about z (SceneBuilders.h).
Scene turnedSquareOverFloor() { return test::squareOverFloor(30.0); }

TEST(MeshChecks, AFloorWithoutItsEventsHoldsSeveralAspectsInOneFace) {
  const Scene scene = turnedSquareOverFloor();
  const FrameGeometry frame = scene.frame(0);
  const ReferenceIrradiance reference(scene, frame);
  const ReceiverMesh bare(frame.polygons[0]);  // the outline only: one face, lit, penumbra and umbra
  const CompletenessCheck check = checkMeshCompleteness(bare, reference, 1, 64, 1);
  EXPECT_EQ(check.faces, 1);
  ASSERT_EQ(check.inconsistent.size(), 1u);
  EXPECT_NE(check.inconsistent.front().firstAspect, check.inconsistent.front().otherAspect);
  EXPECT_EQ(check.inconsistent.front().polygonId, 0);
}

TEST(MeshChecks, TheCompleteMeshHoldsOneAspectPerFaceAndItsBackprojectionsAreTheClipping) {
  const Scene scene = turnedSquareOverFloor();
  const ShadowSolution solution(scene, scene.frame(0));
  const ReferenceIrradiance reference(scene, solution.frame());
  const ReceiverMesh& floor = solution.mesher().mesh(0);
  const CompletenessCheck strict = checkMeshCompleteness(floor, reference, 1, 8, 3);
  EXPECT_GT(strict.faces, 9);
  EXPECT_TRUE(strict.inconsistent.empty()) << strict.inconsistent.front().otherAspect;
  EXPECT_EQ(strict.bandSamples, 0);
  // No EEE edges here: the band leaves every sample in.
  EXPECT_EQ(checkMeshCompleteness(floor, reference, 1, 8, 3, nullptr, 0.1).bandSamples, 0);
  const PropagationCheck propagation = checkAgainstWholeClipping(scene, solution);
  EXPECT_EQ(propagation.aspects, static_cast<int>(solution.faces().size()));
  EXPECT_EQ(propagation.keyDifferences, 0);
  EXPECT_EQ(propagation.valueDifferences, 0);
  const std::vector<int> floorOnly{0};
  EXPECT_EQ(checkAgainstWholeClipping(scene, solution, &floorOnly).aspects, static_cast<int>(floor.faces().size()));
}

}  // namespace
}  // namespace penumbra
