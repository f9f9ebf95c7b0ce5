// The incremental update (paper §4) against a full recompute of every frame:
// the same mesh edge for edge with the same event types, the same
// backprojection (irradiance) in every face, valid arrangements after every
// edit, every change inside the motion volume.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "SceneBuilders.h"
#include "SolutionChecks.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/MotionVolumeBuilder.h"
#include "meshing/Refinement.h"
#include "meshing/ShadowSolution.h"

namespace penumbra {
namespace {

using test::SceneBuilder;
using test::expectSameAsFullRecompute;

/// A light over a floor with a static box and a dynamic box whose poses are
/// the sequence to follow.
Scene roomWithMovingBox(const std::vector<RigidScaleTransform>& poses, bool secondLight = false) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  if (secondLight) b.light(test::horizontalRect(1.0, 0.8, 1.5, 1.2, 1.8, false), 30.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({0.3, -0.6, 0.0}, {0.9, 0.1, 0.5}));
  b.object(test::boxFaces({-0.25, -0.2, 0.9}, {0.15, 0.2, 1.1}));
  Scene scene = b.build();
  scene.objects[2].dynamic = true;
  scene.objects[2].poses = poses;
  scene.size = scene.computeSize();
  return scene;
}

RigidScaleTransform translation(double x, double y, double z) {
  RigidScaleTransform t;
  t.translate = {x, y, z};
  return t;
}

void expectReportSound(const UpdateReport& report, const std::string& what) {
  EXPECT_TRUE(report.incremental) << what << ": " << report.reason;
  EXPECT_EQ(report.piecesOutsideVolume, 0) << what;
}

TEST(MotionVolume, HoldsEveryLineFromTheLightThroughTheBox) {
  const std::vector<Vec3> light = test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false);
  Box3 box;
  box.add({-0.2, -0.1, 0.9});
  box.add({0.1, 0.2, 1.1});
  const MotionVolume volume = buildMotionVolume(0, light, {box}, 20.0, 1e-9);
  EXPECT_GT(volume.volume, 0.0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 l{-0.4 + 0.8 * unit(random), -0.3 + 0.6 * unit(random), 2.0};
    const Vec3 q{box.lo.x + (box.hi.x - box.lo.x) * unit(random), box.lo.y + (box.hi.y - box.lo.y) * unit(random),
                 box.lo.z + (box.hi.z - box.lo.z) * unit(random)};
    for (double s : {0.0, 0.5, 1.0, 2.0, 5.0}) EXPECT_TRUE(volume.contains(l + (q - l) * s, 1e-9));
  }
  // A point beside the box, off every such line, is outside.
  EXPECT_FALSE(volume.contains({1.5, 1.5, 0.0}, 1e-9));
}


TEST(MotionVolume, HullOfAFlatSetHoldsItsSegments) {
  // The crossings bounding a run of a planar EEE family (coincident-boxes-
  // apart: a light edge, an edge parallel to it 8.5e-5 from the third edge's
  // crossing): the lines from the light run to the crossings, all in one
  // plane. Its thickened hull had sliver facets whose double normals cut off
  // part of it, and the box the run's lines pass through was judged apart.
  const std::vector<Vec3> crossings{{-0.1875, 0.5, 1}, {-0.99995406666666531, -0.99989000000000083, 0.062553000000000969},
                                    {-1, -0.99997479857528337, 0.0625}, {-0.125, 0.5, 1},
                                    {-0.99995053333333184, -0.99989000000000083, 0.062553000000000969},
                                    {-1, -0.99997479857528337, 0.0625}};
  const MotionVolume hull = convexHullVolume(crossings);
  const double margin = 1e-9;
  for (double u : {0.0, 0.25, 0.5, 0.75, 1.0})
    for (double s : {0.0, 0.1, 0.16, 0.5, 0.9, 1.0}) {
      const Vec3 light = crossings[0] + (crossings[3] - crossings[0]) * u;
      EXPECT_TRUE(hull.contains(light + (crossings[2] - light) * s, margin)) << "u " << u << ", s " << s;
    }
  Box3 box;  // the moving box's old pose, which blocks the run's first lines
  box.add({-0.37500005, 0.249999979, 0.81249992});
  box.add({-0.312500046, 0.312499983, 0.874999924});
  EXPECT_TRUE(mayIntersect(hull, box, margin));
}
TEST(IncrementalUpdate, SmallMoveAboveTheFloorEqualsFullRecompute) {
  // The box low over a corner of the floor: its volume covers a small part.
  const Scene scene = roomWithMovingBox({translation(1.0, 1.1, -0.75), translation(1.05, 1.12, -0.75)});
  ShadowSolution solution(scene, scene.frame(0));
  const UpdateReport& report = solution.update(scene.frame(1));
  expectReportSound(report, "frame 1");
  EXPECT_EQ(report.movedObjects, std::vector<int>{2});
  EXPECT_EQ(report.volumeKind.at(0), "union");
  EXPECT_GT(report.dynamicSurfacesRemoved, 0);
  EXPECT_GT(report.dynamicSurfacesAdded, 0);
  EXPECT_GT(report.facesReevaluated, 0);
  EXPECT_LT(report.facesReevaluated, report.facesTotal);  // only the modified faces
  expectSameAsFullRecompute(scene, solution, "frame 1");
}

TEST(IncrementalUpdate, LargeJumpUsesTwoVolumesAndEqualsFullRecompute) {
  const Scene scene = roomWithMovingBox({translation(-1.2, -1.0, 0), translation(1.3, 1.0, -0.3)});
  ShadowSolution solution(scene, scene.frame(0));
  const UpdateReport& report = solution.update(scene.frame(1));
  expectReportSound(report, "jump");
  EXPECT_EQ(report.volumeKind.at(0), "separate");
  expectSameAsFullRecompute(scene, solution, "jump");
}

TEST(IncrementalUpdate, UnchangedPoseCostsNothing) {
  const Scene scene = roomWithMovingBox({translation(0, 0, 0), translation(0, 0, 0)});
  ShadowSolution solution(scene, scene.frame(0));
  const UpdateReport& report = solution.update(scene.frame(1));
  EXPECT_TRUE(report.incremental);
  EXPECT_TRUE(report.movedObjects.empty());
  EXPECT_EQ(report.facesReevaluated, 0);
  EXPECT_EQ(report.segmentsInserted, 0);
}

// Random sequences: translations, rotations, scales, moves into contact
// with and through the static box, out of the light's view and back.
TEST(IncrementalUpdate, RandomMotionSequenceEqualsFullRecomputeEveryFrame) {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<RigidScaleTransform> poses{translation(0, 0, 0)};
  for (int k = 0; k < 7; ++k) {
    RigidScaleTransform t;
    t.translate = {0.6 * unit(random), 0.6 * unit(random), -0.3 + 0.25 * unit(random)};
    if (k % 2 == 1) {
      t.rotationAxis = normalized(Vec3{unit(random), unit(random), 1.0});
      t.rotationDegrees = 40.0 * unit(random);
    }
    if (k % 3 == 2) t.scale = {1.0 + 0.3 * unit(random), 1.0 + 0.3 * unit(random), 1.0 + 0.3 * unit(random)};
    poses.push_back(t);
  }
  poses.push_back(translation(0.55, -0.25, -0.55));  // through the static box's top
  poses.push_back(translation(0.5, -0.25, -0.4));    // resting on the static box (contact)
  poses.push_back(translation(0.0, 0.0, 1.5));       // behind the light: out of its view
  poses.push_back(translation(0.1, 0.1, 0.0));       // back
  const Scene scene = roomWithMovingBox(poses);
  ShadowSolution solution(scene, scene.frame(0));
  for (int k = 1; k < scene.frameCount(); ++k) {
    const std::string what = "frame " + std::to_string(k);
    const UpdateReport& report = solution.update(scene.frame(k));
    expectReportSound(report, what);
    expectSameAsFullRecompute(scene, solution, what);
  }
}

TEST(IncrementalUpdate, TwoLightsUpdateIndependently) {
  const Scene scene = roomWithMovingBox({translation(0, 0, 0), translation(-0.1, 0.05, 0.05)}, true);
  ShadowSolution solution(scene, scene.frame(0));
  const UpdateReport& report = solution.update(scene.frame(1));
  expectReportSound(report, "two lights");
  ASSERT_EQ(report.volumeKind.size(), 2u);
  int volumesPerLight[2] = {0, 0};
  for (const MotionVolume& v : report.motionVolumes) ++volumesPerLight[v.lightId];
  EXPECT_GT(volumesPerLight[0], 0);
  EXPECT_GT(volumesPerLight[1], 0);
  expectSameAsFullRecompute(scene, solution, "two lights");
}

TEST(IncrementalUpdate, TwoObjectsMovingInOneFrameEqualFullRecompute) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-0.6, -0.2, 0.6}, {-0.3, 0.1, 0.8}));
  b.object(test::boxFaces({0.2, -0.1, 0.3}, {0.5, 0.3, 0.5}));
  Scene scene = b.build();
  for (int o : {1, 2}) scene.objects[o].dynamic = true;
  scene.objects[1].poses = {translation(0, 0, 0), translation(0.1, 0.05, 0), translation(0.45, 0.0, -0.2)};
  RigidScaleTransform turned;
  turned.rotationDegrees = 25.0;
  turned.translate = {-0.1, 0.0, 0.1};
  scene.objects[2].poses = {translation(0, 0, 0), turned, translation(-0.2, -0.1, 0.2)};
  scene.size = scene.computeSize();
  ShadowSolution solution(scene, scene.frame(0));
  for (int k = 1; k < scene.frameCount(); ++k) {
    const std::string what = "frame " + std::to_string(k);
    const UpdateReport& report = solution.update(scene.frame(k));
    expectReportSound(report, what);
    EXPECT_EQ(report.movedObjects, (std::vector<int>{1, 2})) << what;
    expectSameAsFullRecompute(scene, solution, what);
  }
}

// Lit triangles kept per face and redone only where a frame changed them
// equal the refinement of the whole frame; in the polygons a move changed,
// the faces it did not change keep theirs.
TEST(LightingCache, RelightingChangedFacesOnlyEqualsRefiningEverything) {
  const Scene scene = roomWithMovingBox(
      {translation(1.0, 1.1, -0.75), translation(1.05, 1.12, -0.75), translation(0.3, 0.2, -0.1)});
  ShadowSolution solution(scene, scene.frame(0));
  LightingCache cache;
  RefinementOptions options;
  options.tolerance = 0.02;
  cache.update(solution, options, nullptr);
  for (int k = 1; k < scene.frameCount(); ++k) {
    const UpdateReport& report = solution.update(scene.frame(k));
    const RefinedLighting cached = cache.update(solution, options, &report.relitReceivers);
    if (k == 1) EXPECT_LT(cache.lastRelit(), static_cast<int>(scene.frame(k).polygons.size()));
    int facesOfRelitPolygons = 0;
    for (int id : report.relitReceivers) facesOfRelitPolygons += static_cast<int>(solution.mesher().mesh(id).faceCount());
    EXPECT_GT(cache.lastRelitFaces(), 0) << "frame " << k;
    EXPECT_LT(cache.lastRelitFaces(), facesOfRelitPolygons) << "frame " << k;
    RefinementOptions sameReference = options;
    sameReference.referenceMaximum = cache.referenceMaximum();
    const RefinedLighting fresh = refineLighting(solution, sameReference);
    ASSERT_EQ(cached.triangles.size(), fresh.triangles.size()) << "frame " << k;
    EXPECT_EQ(cached.stats.maximumIrradiance, fresh.stats.maximumIrradiance);
    EXPECT_EQ(cached.stats.steinerPoints, fresh.stats.steinerPoints);
    for (std::size_t i = 0; i < fresh.triangles.size(); ++i) {
      const LitTriangle &a = cached.triangles[i], &b = fresh.triangles[i];
      ASSERT_EQ(a.polygonId, b.polygonId);
      ASSERT_EQ(a.frameFaceId, b.frameFaceId);
      for (int c = 0; c < 3; ++c) {
        ASSERT_TRUE(a.corners[c] == b.corners[c]) << "frame " << k << " triangle " << i;
        ASSERT_EQ(a.irradiance[c], b.irradiance[c]) << "frame " << k << " triangle " << i;
      }
    }
  }
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

// Three bars at three heights whose images cross: EEE surfaces of three
// occluder edges (type 5) appear, move and vanish as the lowest bar turns
// and slides under the other two.
// A floor smaller than the static box's penumbra: some EEE lines past the
// box's edges meet nothing and leave the grid. Their ends are known (where
// they leave it), so a small motion far from them casts none of those
// families again, and not one wholly; the result is a full recompute's.
TEST(IncrementalUpdate, EeeLinesLeavingTheSceneStillBoundWhatAMotionCanChange) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  b.object({test::horizontalRect(-1, -1, 1, 1, 0.0, true)});
  b.object(test::boxFaces({0.3, -0.6, 0.0}, {0.9, 0.1, 0.5}));
  b.object(test::boxFaces({-0.25, -0.2, 0.9}, {0.15, 0.2, 1.1}));
  Scene scene = b.build();
  scene.objects[2].dynamic = true;
  scene.objects[2].poses = {translation(-0.7, 0.7, -0.5), translation(-0.72, 0.71, -0.5)};
  scene.size = scene.computeSize();
  ShadowSolution solution(scene, scene.frame(0));
  int staticFamilies = 0;
  for (const DiscontinuitySurface& s : solution.mesher().surfaces())
    if (!s.removed && !s.dynamic && s.type == EventType::EeeLightEdge) ++staticFamilies;
  ASSERT_GT(staticFamilies, 0);
  const UpdateReport& report = solution.update(scene.frame(1));
  expectReportSound(report, "frame 1");
  EXPECT_EQ(report.staticEeeRecastWhole, 0);
  EXPECT_LT(report.staticEeeRecast, staticFamilies);
  expectSameAsFullRecompute(scene, solution, "frame 1");
}

TEST(IncrementalUpdate, ThreeCrossingBarsEqualFullRecompute) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 2.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-1.0, -0.04, 1.2}, {1.0, 0.04, 1.25}));
  b.object(test::boxFaces({-0.04, -1.0, 0.8}, {0.04, 1.0, 0.85}));
  b.object(test::boxFaces({-1.0, -0.04, 0.4}, {1.0, 0.04, 0.45}));
  Scene scene = b.build();
  scene.objects[3].dynamic = true;
  RigidScaleTransform first, second, third;
  first.rotationDegrees = 35;
  first.translate = {0.05, 0.1, 0};
  second.rotationDegrees = 40;
  second.translate = {0.08, 0.12, 0};
  third.rotationDegrees = 60;
  third.translate = {-0.2, 0.3, 0.1};
  scene.objects[3].poses = {first, second, third};
  scene.size = scene.computeSize();
  ShadowSolution solution(scene, scene.frame(0));
  EXPECT_GT(solution.mesher().stats().surfacesByType[static_cast<int>(EventType::EeeOccluders)], 0);
  for (int k = 1; k < scene.frameCount(); ++k) {
    const std::string what = "frame " + std::to_string(k);
    expectReportSound(solution.update(scene.frame(k)), what);
    expectSameAsFullRecompute(scene, solution, what);
  }
}

}  // namespace
}  // namespace penumbra
