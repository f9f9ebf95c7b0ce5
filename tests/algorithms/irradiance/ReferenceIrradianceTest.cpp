// Known answers for the exact reference path: closed forms, quadrature,
// symmetry, full blocking, horizon clipping, translation invariance, labels.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SceneBuilders.h"
#include "irradiance/Lambert.h"
#include "irradiance/ReferenceIrradiance.h"

namespace penumbra {
namespace {

using test::SceneBuilder;

// Parallel rectangle a × b at height h over a differential element below one
// corner (Howell's catalogue, C-11): F = 1/(2π) [X/√(1+X²) atan(Y/√(1+X²)) + (X↔Y)].
double cornerFormFactor(double a, double b, double h) {
  const double x = a / h, y = b / h;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * M_PI);
}

// A 1×1 light at z = 1 facing down over the origin, a 4×4 floor facing up.
SceneBuilder lightOverFloor() {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  return b;
}

TEST(LambertFormula, ParallelSquareMatchesFormFactor) {
  const double expected = 100.0 * M_PI * 4 * cornerFormFactor(0.5, 0.5, 1.0);
  const auto light = test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false);
  EXPECT_NEAR(100.0 * unoccludedPolygonFactor({0, 0, 0}, {0, 0, 1}, light), expected, 1e-12 * expected);
}

TEST(LambertFormula, HoleWoundBackwardsSubtracts) {
  const Vec3 x{0, 0, 0}, n{0, 0, 1};
  auto outer = test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, true);
  auto hole = test::horizontalRect(-0.1, -0.1, 0.1, 0.1, 1.0, false);
  const double whole = lambertLoopFactor(x, n, outer);
  const double inner = -lambertLoopFactor(x, n, hole);
  EXPECT_GT(inner, 0.0);
  EXPECT_NEAR(lambertLoopFactor(x, n, outer) + lambertLoopFactor(x, n, hole), whole - inner, 1e-15);
  EXPECT_NEAR(inner, M_PI * 4 * cornerFormFactor(0.1, 0.1, 1.0), 1e-13);
}

TEST(ReferenceIrradiance, UnoccludedParallelSquareIsClosedForm) {
  const Scene scene = lightOverFloor().build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  const double expected = 100.0 * M_PI * 4 * cornerFormFactor(0.5, 0.5, 1.0);
  EXPECT_NEAR(reference.irradiance({0, 0, 0}, 0), expected, 1e-12 * expected);
  // Below a corner of the light: one quarter of the 1×1 form factor pattern.
  const double corner = 100.0 * M_PI * cornerFormFactor(1.0, 1.0, 1.0);
  EXPECT_NEAR(reference.irradiance({0.5, 0.5, 0}, 0), corner, 1e-12 * corner);
}

TEST(ReferenceIrradiance, TiltedReceiverMatchesQuadrature) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    // A receiver tilted so the whole light stays in front of it.
    const Vec3 normal = normalized(Vec3{0.3 * unit(random), 0.3 * unit(random), 1.0});
    const Vec3 t1 = normalized(cross(normal, {1, 0, 0}));
    const Vec3 t2 = cross(normal, t1);
    const Vec3 p{0.4 * unit(random), 0.4 * unit(random), 0.0};
    SceneBuilder b;
    b.light(test::horizontalRect(-0.5, -0.3, 0.5, 0.3, 1.0, false), 10.0);
    b.object({{p - t1 - t2, p + t1 - t2, p + t1 + t2, p - t1 + t2}});
    const Scene scene = b.build();
    const FrameGeometry frame = scene.frame(0);
    ReferenceIrradiance reference(scene, frame);
    const double expected = test::quadratureIrradiance(p, frame.polygons[0].normal, {-0.5, -0.3, 1.0},
                                                       {1, 0, 0}, {0, 0.6, 0}, 10.0);
    EXPECT_NEAR(reference.irradiance(p, 0), expected, 1e-10 * expected) << "trial " << trial;
  }
}

TEST(ReferenceIrradiance, HorizonClipsLightBelowReceiverPlane) {
  // Receiver plane x + 0.2 z = 0 through the origin cuts the light (z = 1) at
  // x = -0.2, parallel to its edges: the part in front is [-0.2, 0.5] × [-0.5, 0.5].
  const Vec3 normal = normalized(Vec3{1, 0, 0.2});
  const Vec3 t1{0, 1, 0};
  const Vec3 t2 = cross(normal, t1);
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({{-t1 - t2, t1 * -1 + t2, t1 + t2, t1 - t2}});
  Scene scene = b.build();
  FrameGeometry frame = scene.frame(0);
  if (dot(frame.polygons[0].normal, normal) < 0) {  // make sure it faces +normal
    std::reverse(scene.objects[0].polygons[0].begin(), scene.objects[0].polygons[0].end());
    frame = scene.frame(0);
  }
  ReferenceIrradiance reference(scene, frame);
  const double expected = test::quadratureIrradiance({0, 0, 0}, normal, {-0.2, -0.5, 1.0}, {0.7, 0, 0},
                                                     {0, 1, 0}, 100.0);
  const double full = test::quadratureIrradiance({0, 0, 0}, normal, {-0.5, -0.5, 1.0}, {1, 0, 0},
                                                 {0, 1, 0}, 100.0);
  EXPECT_NEAR(reference.irradiance({0, 0, 0}, 0), expected, 1e-10 * expected);
  EXPECT_GT(full, expected);  // the clamp matters: unclipped it would differ
  const VisibleRegion region = reference.visibleRegion({0, 0, 0}, 0, 0);
  ASSERT_EQ(region.loops.size(), 1u);
  int horizonVertices = 0;
  for (const auto& label : region.loops[0].labels)
    horizonVertices += label.kind == RegionVertexLabel::Kind::HorizonVertex;
  EXPECT_EQ(horizonVertices, 2);
}

TEST(ReferenceIrradiance, HalfPlaneOccluderHidesExactlyHalf) {
  SceneBuilder b = lightOverFloor();
  b.object({test::horizontalRect(-3, -3, 0, 3, 0.5, true)});  // edge in the plane x = 0
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  for (double y : {0.0, 0.3, -0.7}) {
    const double unoccluded = 100.0 * unoccludedPolygonFactor({0, y, 0}, {0, 0, 1}, scene.lights[0].polygon);
    EXPECT_NEAR(reference.irradiance({0, y, 0}, 0), 0.5 * unoccluded, 1e-12 * unoccluded) << y;
  }
  const VisibleRegion region = reference.visibleRegion({0, 0, 0}, 0, 0);
  ASSERT_EQ(region.loops.size(), 1u);
  int lightVertices = 0, edgeCrossings = 0;
  for (const auto& label : region.loops[0].labels) {
    lightVertices += label.kind == RegionVertexLabel::Kind::LightVertex;
    edgeCrossings += label.kind == RegionVertexLabel::Kind::LightEdgeOccluderEdge;
  }
  EXPECT_EQ(lightVertices, 2);
  EXPECT_EQ(edgeCrossings, 2);
}

// The clipping's shortcuts (whole convex polygons projected without the
// shaft's sides, triangles for the others, pieces crossing the point's level
// clipped) against the same half-plane answer: a non-convex occluder whose
// edge in the plane x = 0 hides half the light, one far wider than the
// light, and a tilted quad that reaches below the point's level.
TEST(ReferenceIrradiance, EveryKindOfOccluderPieceHidesTheSameHalf) {
  const std::vector<std::vector<std::vector<Vec3>>> occluders = {
      // An L (non-convex: triangulated), its long edge on x = 0.
      {{{-3, -3, 0.5}, {0, -3, 0.5}, {0, 3, 0.5}, {-1, 3, 0.5}, {-1, -1, 0.5}, {-3, -1, 0.5}}},
      // A quad far wider than the light, projected whole.
      {test::horizontalRect(-300, -300, 0, 300, 0.2, true)},
      // A tilted quad reaching from z = 0.9 at x = 0 down to below the floor.
      {{{0, -3, 0.9}, {-2, -3, -0.2}, {-2, 3, -0.2}, {0, 3, 0.9}}},
  };
  for (std::size_t k = 0; k < occluders.size(); ++k) {
    SceneBuilder b = lightOverFloor();
    b.object(occluders[k]);
    const Scene scene = b.build();
    const FrameGeometry frame = scene.frame(0);
    const ReferenceIrradiance reference(scene, frame);
    for (double y : {0.0, 0.3, -0.7}) {
      const double unoccluded = 100.0 * unoccludedPolygonFactor({0, y, 0}, {0, 0, 1}, scene.lights[0].polygon);
      EXPECT_NEAR(reference.irradiance({0, y, 0}, 0), 0.5 * unoccluded, 1e-12 * unoccluded)
          << "occluder " << k << " y " << y;
    }
  }
}

TEST(ReferenceIrradiance, LargerOccluderBlocksEverything) {
  SceneBuilder b = lightOverFloor();
  b.object({test::horizontalRect(-1, -1, 1, 1, 0.5, true)});
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  EXPECT_EQ(reference.irradiance({0, 0, 0}, 0), 0.0);
  EXPECT_EQ(reference.irradiance({0.2, -0.1, 0}, 0), 0.0);
  EXPECT_TRUE(reference.visibleRegion({0, 0, 0}, 0, 0).loops.empty());
  EXPECT_GT(reference.irradiance({1.9, 1.9, 0}, 0), 0.0);  // beyond the umbra
}

TEST(ReferenceIrradiance, OccludersBehindLightOrReceiverDoNothing) {
  SceneBuilder b = lightOverFloor();
  b.object({test::horizontalRect(-1, -1, 1, 1, 1.5, true)});   // above the light
  b.object({test::horizontalRect(-1, -1, 1, 1, -0.5, true)});  // below the floor
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  const double expected = 100.0 * M_PI * 4 * cornerFormFactor(0.5, 0.5, 1.0);
  EXPECT_NEAR(reference.irradiance({0, 0, 0}, 0), expected, 1e-12 * expected);
}

TEST(ReferenceIrradiance, HoleInTheMiddleSubtractsClosedForm) {
  // A small square occluder centred between light and point: the visible part
  // is the light with a square hole, whose solid angle is again a closed form.
  SceneBuilder b = lightOverFloor();
  b.object({test::horizontalRect(-0.05, -0.05, 0.05, 0.05, 0.5, true)});
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  const double expected = 100.0 * M_PI * 4 * (cornerFormFactor(0.5, 0.5, 1.0) - cornerFormFactor(0.1, 0.1, 1.0));
  EXPECT_NEAR(reference.irradiance({0, 0, 0}, 0), expected, 1e-12 * expected);
  const VisibleRegion region = reference.visibleRegion({0, 0, 0}, 0, 0);
  ASSERT_EQ(region.loops.size(), 2u);
  int holes = 0;
  for (const auto& loop : region.loops) {
    holes += loop.hole;
    if (loop.hole)
      for (const auto& label : loop.labels) EXPECT_EQ(label.kind, RegionVertexLabel::Kind::OccluderVertex);
  }
  EXPECT_EQ(holes, 1);
}

// The clipping visits the polygons of the voxels its shaft may meet, not the
// scene: hundreds of squares and boxes around the shaft (none can hide the
// light from these points) leave the closed form of a hole in the middle,
// wherever it falls in the grid.
TEST(ReferenceIrradiance, OnlyOccludersInTheShaftCount) {
  SceneBuilder b = lightOverFloor();
  b.object({test::horizontalRect(-0.05, -0.05, 0.05, 0.05, 0.5, true)});
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = -1.95 + 0.2 * i, y = -1.95 + 0.2 * j;
      if (std::fabs(x) < 0.8 && std::fabs(y) < 0.8) continue;  // projects beyond the light from both points
      if ((i + j) % 3 == 0)
        b.object(test::boxFaces({x - 0.05, y - 0.05, 0.45}, {x + 0.05, y + 0.05, 0.55}));
      else
        b.object({test::horizontalRect(x - 0.05, y - 0.05, x + 0.05, y + 0.05, 0.5, true)});
    }
  const Scene scene = b.build();
  ASSERT_GT(scene.frame(0).polygons.size(), 800u);
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  const auto& light = scene.lights[0].polygon;
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{0.3, 0.2, 0}}) {
    // The square at z = 0.5, seen from p, hides its double about p on the light.
    const auto hole = test::horizontalRect(2 * -0.05 - p.x, 2 * -0.05 - p.y, 2 * 0.05 - p.x, 2 * 0.05 - p.y, 1.0, false);
    const double expected =
        100.0 * (unoccludedPolygonFactor(p, {0, 0, 1}, light) - unoccludedPolygonFactor(p, {0, 0, 1}, hole));
    EXPECT_NEAR(reference.irradiance(p, 0), expected, 1e-12 * expected) << p;
  }
}

TEST(ReferenceIrradiance, AspectIsStableInsideAFaceAndChangesAcrossAnEvent) {
  SceneBuilder b = lightOverFloor();
  b.object(test::boxFaces({-0.05, -0.05, 0.45}, {0.05, 0.05, 0.55}));
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  // Both points lie under the box's bottom face: its image is a hole in the light.
  const std::string a = reference.visibleRegion({0.01, 0.02, 0}, 0, 0).aspectKey();
  const std::string c = reference.visibleRegion({0.03, -0.01, 0}, 0, 0).aspectKey();
  EXPECT_EQ(a, c);
  // Far out in the penumbra the box's image crosses the light's boundary.
  const std::string far = reference.visibleRegion({0.9, 0.0, 0}, 0, 0).aspectKey();
  EXPECT_NE(a, far);
}

// Clipping among some objects only: with every object it is the whole
// clipping; without the one hiding a part, that part is kept when it is
// known and dropped (counted) when not.
TEST(ReferenceIrradiance, ClippingAmongObjectsKeepsKnownPartsAndDropsHiddenOnes) {
  SceneBuilder b = lightOverFloor();
  b.object({test::horizontalRect(-0.05, -2, 0.05, 2, 0.5, true)});  // 1: splits the light in two
  b.object({test::horizontalRect(0.0, -2, 2, 2, 0.75, true)});      // 2: hides the right part whole
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  ReferenceIrradiance reference(scene, frame);
  const Vec3 p{0.0, 0.1, 0.0};
  const VisibleRegion whole = reference.visibleRegion(p, 0, 0);
  ASSERT_EQ(whole.loops.size(), 1u) << "only the left part is lit";
  int hidden = 0;
  const auto nothingKnown = [](const std::string&) { return false; };
  const VisibleRegion all = reference.visibleRegionAmong(p, 0, 0, {0, 1, 2}, nothingKnown, hidden);
  EXPECT_EQ(all.aspectKey(), whole.aspectKey());
  EXPECT_EQ(all.irradiance, whole.irradiance);
  EXPECT_EQ(hidden, 0);
  // Without the plate: both parts are left; the right one is hidden whole.
  const VisibleRegion dropped = reference.visibleRegionAmong(p, 0, 0, {1}, nothingKnown, hidden);
  EXPECT_EQ(dropped.aspectKey(), whole.aspectKey());
  EXPECT_NEAR(dropped.irradiance, whole.irradiance, 1e-12 * whole.irradiance);
  EXPECT_EQ(hidden, 1);
  // A known part is kept without looking (what the caller vouches for).
  std::string rightKey;
  const auto rightKnown = [&](const std::string& key) {
    if (key != loopKey(whole.loops[0])) rightKey = key;
    return key != loopKey(whole.loops[0]);
  };
  const VisibleRegion kept = reference.visibleRegionAmong(p, 0, 0, {1}, rightKnown, hidden);
  EXPECT_EQ(kept.loops.size(), 2u);
  EXPECT_FALSE(rightKey.empty());
  EXPECT_GT(kept.irradiance, 1.5 * whole.irradiance);
}

TEST(ReferenceIrradiance, InvariantUnderTranslatingTheScene) {
  SceneBuilder b = lightOverFloor();
  b.object(test::boxFaces({-0.3, -0.2, 0.3}, {0.1, 0.25, 0.5}));
  b.object(test::boxFaces({0.2, -0.4, 0.55}, {0.5, 0.1, 0.7}));
  const Scene scene = b.build();
  const Vec3 offset{1e3, -1e3, 1e3};
  const Scene moved = test::translated(scene, offset);
  const FrameGeometry frame = scene.frame(0), movedFrame = moved.frame(0);
  ReferenceIrradiance reference(scene, frame), movedReference(moved, movedFrame);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  const double maximum = 100.0 * M_PI * 4 * cornerFormFactor(0.5, 0.5, 1.0);
  int shadowed = 0;
  for (int i = 0; i < 40; ++i) {
    const Vec3 p{coordinate(random), coordinate(random), 0.0};
    const double e = reference.irradiance(p, 0);
    const double unoccluded = 100.0 * unoccludedPolygonFactor(p, {0, 0, 1}, scene.lights[0].polygon);
    shadowed += e < unoccluded * (1 - 1e-6);
    EXPECT_NEAR(movedReference.irradiance(p + offset, 0), e, 1e-9 * maximum) << p;
  }
  EXPECT_GT(shadowed, 5);  // the test exercises occlusion, not just the light
}

}  // namespace
}  // namespace penumbra
