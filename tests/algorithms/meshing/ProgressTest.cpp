// Progress reports from inside a full build, and cancellation through them.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "SceneBuilders.h"
#include "meshing/ShadowSolution.h"
#include "scene/SceneError.h"

namespace penumbra {
namespace {

Scene boxesOverFloor() {
  test::SceneBuilder b;
  b.light(test::horizontalRect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0);
  b.object({test::horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object(test::boxFaces({0.3, -0.6, 0.0}, {0.9, 0.1, 0.5}));
  b.object(test::boxFaces({-0.25, -0.2, 0.9}, {0.15, 0.2, 1.1}));
  return b.build();
}

TEST(Progress, FullBuildReportsRisingFractionsUpToOne) {
  const Scene scene = boxesOverFloor();
  std::vector<double> seen;
  MesherOptions options;
  options.progress = [&](double done) {
    seen.push_back(done);
    return true;
  };
  const ShadowSolution solution(scene, scene.frame(0), options);
  ASSERT_GE(seen.size(), 10u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1], seen[i]) << i;
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_LT(seen.front(), 0.1);
  EXPECT_EQ(seen.back(), 1.0) << "the last report says done";
  // Some reports come from the backprojections (the second half).
  EXPECT_GT(std::count_if(seen.begin(), seen.end(), [](double f) { return f > 0.5; }), 0);
}

TEST(Progress, ReturningFalseStopsTheBuild) {
  const Scene scene = boxesOverFloor();
  for (const double stopAt : {0.1, 0.45, 0.7}) {
    int calls = 0;
    double last = 0.0;
    MesherOptions options;
    options.progress = [&](double done) {
      ++calls;
      last = done;
      return done < stopAt;
    };
    EXPECT_THROW(ShadowSolution(scene, scene.frame(0), options), OperationCancelled) << stopAt;
    EXPECT_GE(last, stopAt);
    EXPECT_LT(last, 1.0) << "stopped before the end";
  }
}

}  // namespace
}  // namespace penumbra
