// Backprojections carried across the mesh (meshing/BackprojectionPropagation.h)
// against the whole reference clipping at every face: the same labelled
// aspect and the same irradiance, in full builds and after incremental
// updates.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "SceneBuilders.h"
#include "SolutionChecks.h"
#include "meshing/ShadowSolution.h"

namespace penumbra {
namespace {

using test::SceneBuilder;
using test::compareWithWholeClipping;
using test::Comparison;

using test::twoLightsTwoBoxes;

TEST(BackprojectionPropagation, EqualsTheWholeClippingOnEveryFaceWithTwoLights) {
  const Scene scene = twoLightsTwoBoxes();
  const ShadowSolution solution(scene, scene.frame(0));
  const BackprojectionCounts& counts = solution.backprojectionCounts();
  EXPECT_GT(counts.carried, 100) << "edges of one light leave the other light's backprojection as it is";
  EXPECT_GT(counts.edited, 30) << "across one event of a light its backprojection is edited by the event";
  EXPECT_GT(counts.editedStrips, 0) << "box edges parallel to the lights' edges: strip events edited";
  EXPECT_LT(counts.editedStrips, counts.edited);
  EXPECT_GT(counts.clipped, 0) << "seeds, faces across contacts and where the edit refuses";
  EXPECT_EQ(counts.reclipped, 0);
  const Comparison c = compareWithWholeClipping(scene, solution);
  EXPECT_GT(c.aspects, 200);
  EXPECT_EQ(c.keyDifferences, 0) << c.examples;
  EXPECT_EQ(c.valueDifferences, 0) << c.examples;
}

// Without the edits every face across an event is clipped whole: the same result.
TEST(BackprojectionPropagation, ClippingAcrossEveryEventEqualsTheWholeClipping) {
  const Scene scene = twoLightsTwoBoxes();
  MesherOptions options;
  options.backprojection = BackprojectionMethod::Clip;
  const ShadowSolution solution(scene, scene.frame(0), options);
  const BackprojectionCounts& counts = solution.backprojectionCounts();
  EXPECT_EQ(counts.edited, 0);
  EXPECT_GT(counts.carried, 100);
  EXPECT_GT(counts.clipped, 100);
  const Comparison c = compareWithWholeClipping(scene, solution);
  EXPECT_EQ(c.keyDifferences, 0) << c.examples;
  EXPECT_EQ(c.valueDifferences, 0) << c.examples;
}

// Reclipping across an event clips only the neighbour's and the event's
// objects again; a part of the light they leave visible that another object hides
// whole must then be dropped. A tilted bar splits the light in two as seen
// from the floor below it; a plate nearer the light, whose edge hides behind
// the bar, covers the right part whole: the floor's events are the bar's
// with the light's left side, and the plate never labels those faces' light.
MesherOptions reclipping() {
  MesherOptions options;
  options.backprojection = BackprojectionMethod::Reclip;
  return options;
}

TEST(BackprojectionPropagation, ReclippingAcrossEventsEqualsTheWholeClipping) {
  const Scene scene = twoLightsTwoBoxes();
  const ShadowSolution solution(scene, scene.frame(0), reclipping());
  const BackprojectionCounts& counts = solution.backprojectionCounts();
  EXPECT_GT(counts.carried, 100);
  EXPECT_GT(counts.reclipped, 100) << "across events of a light, its backprojection is clipped among fewer objects";
  EXPECT_GT(counts.clipped, 0) << "seeds, and faces across contacts";
  const Comparison c = compareWithWholeClipping(scene, solution);
  EXPECT_EQ(c.keyDifferences, 0) << c.examples;
  EXPECT_EQ(c.valueDifferences, 0) << c.examples;
}

TEST(BackprojectionPropagation, DropsPartsAnotherObjectHidesWhole) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 2.0, false), 100.0);
  b.object({test::horizontalRect(-3, -3, 3, 3, 0.0, true)});
  // The bar, and the plate (its edge not parallel to the bar's).
  b.object({{{-0.03125, -0.65625, 1.0}, {0.28125, -0.59375, 1.0}, {0.03125, 0.65625, 1.0}, {-0.28125, 0.59375, 1.0}}});
  b.object({{{0.25, -1.25, 1.5}, {1.5, -1.25, 1.5}, {1.5, 1.25, 1.5}, {-0.125, 1.25, 1.5}}});  // the plate
  const Scene scene = b.build();
  const ShadowSolution solution(scene, scene.frame(0), reclipping());
  const BackprojectionCounts& counts = solution.backprojectionCounts();
  EXPECT_GT(counts.reclipped, 20);
  EXPECT_GT(counts.hiddenParts, 0) << "the plate's part of the light is clipped again and dropped";
  const Comparison c = compareWithWholeClipping(scene, solution);
  EXPECT_EQ(c.keyDifferences, 0) << c.examples;
  EXPECT_EQ(c.valueDifferences, 0) << c.examples;
}

TEST(BackprojectionPropagation, SameCornerValuesAsSeedingEveryFace) {
  const Scene scene = twoLightsTwoBoxes();
  MesherOptions seeded;
  seeded.backprojection = BackprojectionMethod::Seed;
  const ShadowSolution propagated(scene, scene.frame(0)), reference(scene, scene.frame(0), seeded);
  EXPECT_EQ(reference.backprojectionCounts().carried, 0);
  EXPECT_GT(propagated.backprojectionCounts().carried, 0);
  const auto a = propagated.litTriangles(), b = reference.litTriangles();
  ASSERT_EQ(a.size(), b.size());
  double maximum = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      maximum = std::max(maximum, b[i].irradiance[k]);
      worst = std::max(worst, std::fabs(a[i].irradiance[k] - b[i].irradiance[k]));
    }
  EXPECT_GT(maximum, 0.0);
  EXPECT_LE(worst, 1e-9 * maximum);
}

TEST(BackprojectionPropagation, EqualsTheWholeClippingAfterIncrementalUpdates) {
  SceneBuilder b;
  b.light(test::horizontalRect(-0.5, -0.5, 0.5, 0.5, 2.0, false), 100.0);
  b.light(test::horizontalRect(1.0, 0.8, 1.4, 1.2, 1.8, false), 40.0);
  b.object({test::horizontalRect(-3, -3, 3, 3, 0.0, true)});
  b.object(test::boxFaces({-0.6, -0.6, 0.0}, {-0.1, 0.2, 0.4}));
  b.object(test::boxFaces({-0.2, -0.2, 0.6}, {0.2, 0.2, 0.9}));
  Scene scene = b.build();
  std::vector<RigidScaleTransform> poses(4);
  poses[1].translate = {0.3, 0.1, 0.0};
  poses[2].translate = {0.5, -0.2, 0.3};
  poses[3].translate = {0.9, 0.4, 0.1};
  poses[3].rotationAxis = {0, 0, 1};
  poses[3].rotationDegrees = 25;
  scene.objects[2].dynamic = true;
  scene.objects[2].poses = poses;
  scene.size = scene.computeSize();
  for (const MesherOptions& options : {MesherOptions{}, reclipping()}) {
    ShadowSolution solution(scene, scene.frame(0), options);
    const std::string method = options.backprojection == BackprojectionMethod::Reclip ? "reclip" : "propagate";
    for (int k = 1; k < 4; ++k) {
      const UpdateReport& report = solution.update(scene.frame(k));
      ASSERT_TRUE(report.incremental) << "frame " << k;
      EXPECT_GT(solution.backprojectionCounts().carried, 0) << method << " frame " << k;
      if (method == "propagate") EXPECT_GT(solution.backprojectionCounts().edited, 0) << "frame " << k;
      const Comparison c = compareWithWholeClipping(scene, solution);
      EXPECT_EQ(c.keyDifferences, 0) << method << " frame " << k << "\n" << c.examples;
      EXPECT_EQ(c.valueDifferences, 0) << method << " frame " << k << "\n" << c.examples;
    }
  }
}

}  // namespace
}  // namespace penumbra
