// The grid regions the casts search (DiscontinuityMesherImpl.h): filters
// that may hold more than the lines they stand for, never less.

#include <gtest/gtest.h>

#include <random>

#include "meshing/DiscontinuityMesherImpl.h"

namespace penumbra {
namespace {

bool inside(const Box3& box, const Vec3& p, double slack) {
  for (int i = 0; i < 3; ++i)
    if (p[i] < box.lo[i] - slack || p[i] > box.hi[i] + slack) return false;
  return true;
}

// Lines from a light segment at z = 1 through two edges just under it (the
// cone of their directions spreads to nearly half the sphere): every point
// up to the reach beyond the edges lies in the box. The far points of the
// extreme directions alone (the boxes before session 7) miss some.
TEST(SearchRegions, LinesBeyondBoxHoldsEveryLineOfAWideCone) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double reach = 10.0;
  int missedByExtremes = 0, narrower = 0;  // boxes narrower than the cube of the reach
  for (int trial = 0; trial < 40; ++trial) {
    const double depth = trial % 3 == 0 ? 1e-3 : trial % 3 == 1 ? 1.5 : 3.0;  // just under the light, or below
    const std::vector<Vec3> origins{{-0.5, unit(random) - 0.5, 1.0}, {0.5, unit(random) - 0.5, 1.0}};
    std::vector<Vec3> through;
    for (int k = 0; k < 4; ++k) through.push_back({unit(random) * 0.6 - 0.3, unit(random) * 0.6 - 0.3, 1.0 - depth * (0.5 + unit(random))});
    const Box3 box = linesBeyondBox(origins, through, reach, false);
    narrower += box.hi.z < 1.0 + 0.5 * reach;  // the cube reaches up by the reach
    Box3 extremes;
    for (const Vec3& p : through)
      for (const Vec3& o : origins) {
        extremes.add(p);
        extremes.add(p + normalized(p - o) * reach);
      }
    for (int line = 0; line < 500; ++line) {
      const double s = unit(random), u = unit(random);
      const Vec3 o = origins[0] * (1 - s) + origins[1] * s;
      const Vec3 x = (through[0] * (1 - u) + through[1] * u) * 0.5 + (through[2] * (1 - u) + through[3] * u) * 0.5;
      const Vec3 far = x + normalized(x - o) * (reach * unit(random));
      EXPECT_TRUE(inside(box, far, 1e-12 * reach)) << far;
      missedByExtremes += !inside(extremes, far, 1e-12 * reach);
    }
  }
  EXPECT_GT(missedByExtremes, 0);
  EXPECT_GT(narrower, 5);
}

TEST(SearchRegions, LinesBeyondBoxIsACubeOfTheReachWhenWide) {
  const Box3 box = linesBeyondBox({{0, 0, 1}}, {{0.2, 0.1, 0.9}}, 5.0, true);
  EXPECT_DOUBLE_EQ(box.lo.x, 0.2 - 5.0);
  EXPECT_DOUBLE_EQ(box.hi.z, 0.9 + 5.0);
}

// An apex 1.4e-14 from the segment's line: the fan may span half of a plane
// the doubles cannot place, so the region is everywhere (an empty piece).
TEST(SearchRegions, FanOfAnApexWithinRoundingOfItsSegmentIsEverywhere) {
  const auto region = fanRegion({0.3, -0.3, 1.0 - 1.4e-14}, {-0.5, -0.3, 1.0}, {0.5, -0.3, 1.0}, 10.0, true);
  ASSERT_EQ(region.size(), 1u);
  EXPECT_TRUE(region.front().empty());
  const auto clear = fanRegion({0.3, -0.3, 0.9}, {-0.5, -0.3, 1.0}, {0.5, -0.3, 1.0}, 10.0, true);
  ASSERT_FALSE(clear.empty());
  for (const auto& piece : clear) EXPECT_EQ(piece.size(), 3u);
}

}  // namespace
}  // namespace penumbra
