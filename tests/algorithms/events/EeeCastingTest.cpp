// EEE families: which are planar (their traces straight).

#include <gtest/gtest.h>

#include "events/EeeCasting.h"

namespace penumbra {
namespace {

EeeFamily family(const Vec3& l0, const Vec3& l1, const Vec3& a1, const Vec3& b1, const Vec3& a2, const Vec3& b2) {
  return {toExact(l0), toExact(l1), toExact(a1), toExact(b1), toExact(a2), toExact(b2), {}};
}

TEST(EeeFamily, ThreeSkewLinesAreNotPlanar) {
  // A light edge along x at z = 1, an occluder edge along y at z = 0.6, a
  // vertical one: pairwise skew, a hyperbolic paraboloid's rulings.
  EXPECT_FALSE(eeeFamilyIsPlanar(family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.2, -1, 0.6}, {0.2, 1, 0.6},
                                        {-0.3, 0.1, 0}, {-0.3, 0.1, 0.5})));
}

TEST(EeeFamily, ALightEdgeParallelToAnOccluderEdgeMakesItPlanar) {
  EXPECT_TRUE(eeeFamilyIsPlanar(family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {-1, 0.1, 0.6}, {1, 0.1, 0.6},
                                       {-0.3, 0.1, 0}, {-0.3, 0.1, 0.5})));
  // The second occluder edge parallel to the light edge, too.
  EXPECT_TRUE(eeeFamilyIsPlanar(family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {-0.3, 0.1, 0}, {-0.3, 0.1, 0.5},
                                       {-1, 0.1, 0.6}, {1, 0.1, 0.6})));
}

TEST(EeeFamily, OccluderEdgesMeetingAtAPointMakeItPlanar) {
  EXPECT_TRUE(eeeFamilyIsPlanar(family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0, 0, 0.5}, {0.4, 0.3, 0.5},
                                       {0, 0, 0.5}, {-0.2, 0.4, 0.2})));
}

TEST(EeeFamily, AnOccluderEdgeMeetingTheLightEdgeMakesItPlanar) {
  EXPECT_TRUE(eeeFamilyIsPlanar(family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.1, 0.5, 1}, {0.2, -0.4, 0.3},
                                       {-0.3, 0.1, 0}, {-0.3, 0.1, 0.5})));
}

}  // namespace
}  // namespace penumbra
