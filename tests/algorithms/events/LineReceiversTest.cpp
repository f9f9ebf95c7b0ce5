#include "events/LineReceivers.h"

#include <gtest/gtest.h>

#include "scene/HidingRule.h"
#include "scene/PolygonPlane.h"

namespace penumbra {
namespace {

TEST(LineReceivers, WithoutExemptionsTheNearestAndItsTiesAreReached) {
  const std::vector<LineHit> hits{{ExactFT(1), 4}, {ExactFT(1), 7}, {ExactFT(2), 1}, {ExactFT(3), 2}};
  EXPECT_EQ(reachedHits(hits, {}), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(reachedHits({}, {}).empty());
}

TEST(LineReceivers, AFartherHitIsReachedOnlyWhereEveryNearerPolygonIsExempt) {
  // Polygon 1 is exempt from hiding 2 (a copy a hair in front of it), not 3.
  const HidingExemption exempt = [](int occluder, int receiver) { return occluder == 1 && receiver == 2; };
  const std::vector<LineHit> hits{{ExactFT(1), 1}, {ExactFT(1) + ExactFT(1) / 1000000, 2}, {ExactFT(5), 3}};
  EXPECT_EQ(reachedHits(hits, exempt), (std::vector<std::size_t>{0, 1}));
  // 2 in front of 1: 2 is not exempt from hiding 1.
  const std::vector<LineHit> swapped{{ExactFT(1), 2}, {ExactFT(2), 1}};
  EXPECT_EQ(reachedHits(swapped, exempt), (std::vector<std::size_t>{0}));
  // Past a polygon that is not exempt, nothing farther is reached, even
  // where the remaining nearer ones are.
  const std::vector<LineHit> blocked{{ExactFT(1), 1}, {ExactFT(2), 3}, {ExactFT(3), 2}};
  EXPECT_EQ(reachedHits(blocked, exempt), (std::vector<std::size_t>{0}));
}

TEST(HidingRule, PolygonsOnOrBehindTheReceiverPlaneToRoundingHideNothingOfIt) {
  const double size = 10.0;
  const ScenePolygon floor = makeScenePolygon(0, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  auto square = [](int id, double z) { return makeScenePolygon(id, {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}}); };
  EXPECT_TRUE(hidesNothingOf(square(1, 0.0), floor, size));                         // coincident
  EXPECT_TRUE(hidesNothingOf(square(1, 0.5 * kHidingSlack * size), floor, size));   // within rounding in front
  EXPECT_FALSE(hidesNothingOf(square(1, 2.0 * kHidingSlack * size), floor, size));  // beyond it
  EXPECT_TRUE(hidesNothingOf(square(1, -1.0), floor, size));                        // behind
  // A wall standing on the floor rises in front of it.
  const ScenePolygon wall = makeScenePolygon(2, {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}});
  EXPECT_FALSE(hidesNothingOf(wall, floor, size));
  const FrameGeometry frame{0, {floor, square(1, 0.0), wall}};
  const HidingExemption exempt = hidingExemptionOf(frame, size);
  EXPECT_TRUE(exempt(1, 0));
  EXPECT_FALSE(exempt(2, 0));
}

}  // namespace
}  // namespace penumbra
