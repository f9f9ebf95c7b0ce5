// Rebuilding a labelled visible region at another point of the same mesh face
// gives the exact irradiance there: the backprojection evaluated from its
// generators agrees with the reference clipping.

#include <gtest/gtest.h>

#include <random>

#include "SceneBuilders.h"
#include "irradiance/AspectEvaluation.h"
#include "irradiance/Lambert.h"
#include "irradiance/ReferenceIrradiance.h"
#include "mesh/FaceTriangulation.h"
#include "meshing/DiscontinuityMesher.h"

namespace penumbra {
namespace {

TEST(AspectEvaluation, RebuiltAtTheSamePointEqualsTheReference) {
  test::SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({-0.3, -0.1, 0.4}, {0.1, 0.3, 0.55}));
  b.object(test::boxFaces({0.0, -0.35, 0.6}, {0.25, 0.0, 0.7}));
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  const ReferenceIrradiance reference(scene, frame);
  std::mt19937 random(2);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  int withOccluderLabels = 0;
  for (int i = 0; i < 60; ++i) {
    const Vec3 p{coordinate(random), coordinate(random), 0.0};
    const VisibleRegion region = reference.visibleRegion(p, 0, 0);
    for (const auto& loop : region.loops)
      for (const auto& label : loop.labels)
        withOccluderLabels += label.kind != RegionVertexLabel::Kind::LightVertex;
    EXPECT_NEAR(evaluateAspect(region, scene.lights[0], p, {0, 0, 1}), region.irradiance,
                1e-12 * (1 + region.irradiance))
        << p;
  }
  EXPECT_GT(withOccluderLabels, 20);
}

TEST(AspectEvaluation, FaceAspectGivesExactValuesAtOtherPointsAndVerticesOfTheFace) {
  test::SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object({test::horizontalRect(-0.4, -0.4, 0.4, 0.4, 0.5, true)});
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  DiscontinuityMesher mesher(scene, frame);
  mesher.build();
  const ReferenceIrradiance reference(scene, frame);
  const ReceiverMesh& floor = mesher.mesh(0);
  const double maximum = 100.0 * unoccludedPolygonFactor({0, 0, 0}, {0, 0, 1}, scene.lights[0].polygon);
  int checked = 0;
  for (const MeshFace& face : floor.faces()) {
    const Vec3 seed = toVec3(floor.chart().lift(face.interiorPoint));
    const VisibleRegion aspect = reference.visibleRegion(seed, 0, 0);
    for (const MeshTriangle& t : triangulateFace(face)) {
      for (const ExactPoint2* corner : {&t.a, &t.b, &t.c}) {
        const Vec3 v = toVec3(floor.chart().lift(*corner));
        EXPECT_NEAR(evaluateAspect(aspect, scene.lights[0], v, {0, 0, 1}), reference.irradiance(v, 0),
                    1e-9 * maximum)
            << "face " << face.faceId << " vertex " << v;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

// A receiver corner 1.4e-14 under the light's plane (the geometry fuzzer's
// box-top-just-under-light-plane): the light's edge through the horizon
// vertices passes that close to the point, and Lambert's term of that edge
// (nearly π) takes its plane's normal from rebuilt vertices that are off by
// rounding, 2.4e-6 of the value off. The checked evaluation refuses it (the
// exact clipping gives the value); a millimetre lower it is exact.
TEST(AspectEvaluation, CheckedEvaluationRefusesPointsAHairInFrontOfTheLightPlane) {
  test::SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({{{0.30000000000008403, -1.0, 0.0}, {0.30000000000008403, -1.0, 0.99999999999998557},
             {0.30000000000008403, 1.0, 0.99999999999998557}, {0.30000000000008403, 1.0, 0.0}}});
  const Scene scene = b.build();
  const FrameGeometry frame = scene.frame(0);
  const ReferenceIrradiance reference(scene, frame);
  const Vec3 normal = frame.polygons[0].normal;
  ASSERT_LT(normal.x, 0.0);
  const VisibleRegion aspect = reference.visibleRegion({0.30000000000008403, 0.0, 0.5}, 0, 0);
  const Vec3 hair{0.30000000000008403, 0.29999999999996291, 0.99999999999998557};
  EXPECT_FALSE(evaluateAspectChecked(aspect, scene.lights[0], hair, normal).has_value());
  const Vec3 millimetre{0.30000000000008403, 0.29999999999996291, 0.999};
  const auto value = evaluateAspectChecked(aspect, scene.lights[0], millimetre, normal);
  ASSERT_TRUE(value.has_value());
  EXPECT_NEAR(*value, reference.irradiance(millimetre, 0), 1e-9 * 100.0 * M_PI);
}

}  // namespace
}  // namespace penumbra
