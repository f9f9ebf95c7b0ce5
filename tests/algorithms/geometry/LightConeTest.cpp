#include "geometry/LightCone.h"

#include <gtest/gtest.h>

#include <random>

namespace penumbra {
namespace {

const std::vector<Vec3> kLight{{-0.5, -0.5, 3}, {0.5, -0.5, 3}, {0.5, 0.5, 3}, {-0.5, 0.5, 3}};

TEST(LightCone, SegmentsThroughPointsOfTheLinesFromTheLightThroughWMeetTheRightPart) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), spread(-4.0, 4.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 w{spread(random), spread(random), unit(random) * 2.5};
    const LightCone cone(kLight, w, 1e-9 * 10);
    ASSERT_FALSE(cone.degenerate());
    // A light point (its boundary too) and a point of the line from it through W.
    const double u = trial % 5 == 0 ? 0.0 : unit(random), v = trial % 7 == 0 ? 1.0 : unit(random);
    const Vec3 light{-0.5 + u, -0.5 + v, 3};
    const double lambda = trial % 2 == 0 ? unit(random) : 1.0 + 3.0 * unit(random);
    const Vec3 x = light + (w - light) * lambda;
    const Vec3 a = x + Vec3{spread(random), spread(random), spread(random)} * unit(random);
    const Vec3 b = x + (x - a) * unit(random);  // x lies between a and b
    if (lambda < 1) {
      EXPECT_TRUE(cone.mayMeetPyramid(a, b)) << trial;
    } else {
      EXPECT_TRUE(cone.mayMeetBeyond(a, b)) << trial;
    }
  }
}

TEST(LightCone, SegmentsClearOfBothPartsAreRefused) {
  const Vec3 w{0, 0, 1};
  const LightCone cone(kLight, w, 1e-9 * 10);
  // Beside the cone at W's height and beside the pyramid near the light.
  EXPECT_FALSE(cone.mayMeetPyramid({2, -1, 1}, {2, 1, 1}));
  EXPECT_FALSE(cone.mayMeetBeyond({2, -1, 1}, {2, 1, 1}));
  EXPECT_FALSE(cone.mayMeetPyramid({0.6, -1, 2.9}, {0.6, 1, 2.9}));
  // Above the light (behind it): in the infinite cone through the light, not in the pyramid.
  EXPECT_FALSE(cone.mayMeetPyramid({-0.1, 0, 3.5}, {0.1, 0, 3.5}));
  // Below W, inside the cone beyond it; the same segment 1 mm outside its side.
  EXPECT_TRUE(cone.mayMeetBeyond({-0.2, 0, 0}, {0.2, 0, 0}));
  EXPECT_FALSE(cone.mayMeetPyramid({-0.2, 0, 0}, {0.2, 0, 0}));
  EXPECT_FALSE(cone.mayMeetBeyond({0.251, -0.2, 0}, {0.4, 0.2, 0}));
  // Touching the cone's side exactly counts (the margin's side of rounding).
  EXPECT_TRUE(cone.mayMeetBeyond({0.25, -0.2, 0}, {0.4, 0.2, 0}));
  // A segment crossing the pyramid near W, with both ends outside it.
  EXPECT_TRUE(cone.mayMeetPyramid({-1, 0, 1.1}, {1, 0, 1.1}));
}

TEST(LightCone, WOnTheLightsPlaneIsDegenerateAndMeetsEverything) {
  const LightCone cone(kLight, {2, 0, 3}, 1e-9 * 10);
  EXPECT_TRUE(cone.degenerate());
  EXPECT_TRUE(cone.mayMeetPyramid({9, 9, 9}, {9, 9, 8}));
  EXPECT_TRUE(cone.mayMeetBeyond({9, 9, 9}, {9, 9, 8}));
}

}  // namespace
}  // namespace penumbra
