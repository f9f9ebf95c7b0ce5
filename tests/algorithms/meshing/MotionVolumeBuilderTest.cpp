// hullMayMeetBox: the update's test of whether a moved object's box can
// reach the lines of a static EEE run, without building the run's hull.
// It may answer true needlessly (a re-cast too many) but never false where
// the hull meets the box (a re-cast skipped: incremental != full).

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "meshing/MotionVolumeBuilder.h"

namespace penumbra {
namespace {

Box3 boxAround(const Vec3& centre, const Vec3& half) {
  Box3 box;
  box.add(centre - half);
  box.add(centre + half);
  return box;
}

/// Points like an EEE run's crossings: a twisted strip between a segment
/// and another one turned against it, with some sets flattened into a plane;
/// `steps` + 1 points on each segment (a run's hull has 3 crossings at each
/// end: few enough points for the separating axes, many for the hull).
std::vector<Vec3> randomStrip(std::mt19937& random, bool flat, int steps = 8) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec3 a{unit(random), unit(random), 1.0}, b{unit(random), unit(random), 1.0};
  Vec3 c{unit(random), unit(random), 0.1 * unit(random)}, d{unit(random), unit(random), 0.1 * unit(random)};
  if (flat) {  // c and d in the plane of a, b and a point below
    c = a + (b - a) * 0.3 + Vec3{0.2, -0.1, -0.9};
    d = a + (b - a) * 0.8 + (c - a) * 0.5;
  }
  std::vector<Vec3> points;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    points.push_back(a + (b - a) * t);
    points.push_back(c + (d - c) * t);
  }
  return points;
}

TEST(HullMayMeetBox, NeverMissesABoxAroundAPointOfTheHull) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> weight(0.0, 1.0), size(1e-9, 0.05);
  const double margin = 4e-6;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::vector<Vec3> points = randomStrip(random, trial % 3 == 0, trial % 2 ? 8 : 2);
    // A random convex combination of a few points: inside the hull.
    Vec3 inside{0, 0, 0};
    double total = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double w = weight(random);
      inside = inside + points[random() % points.size()] * w;
      total += w;
    }
    inside = inside / total;
    const double h = size(random);
    EXPECT_TRUE(hullMayMeetBox(points, boxAround(inside, {h, h, h}), margin)) << "trial " << trial;
    // A box just outside the hull's point, within the margin, still meets.
    const Vec3 off = inside + Vec3{0, 0, h + 0.5 * margin};
    EXPECT_TRUE(hullMayMeetBox(points, boxAround(off, {h, h, h}), margin)) << "trial " << trial;
  }
}

TEST(HullMayMeetBox, FlatSetOfAPlanarEeeRunMeetsTheBoxItsLinesCross) {
  // The crossings bounding a run of a planar EEE family (coincident-boxes-
  // apart; see MotionVolume.HullOfAFlatSetHoldsItsSegments) and the moving
  // box's old pose, which blocks the run's first lines.
  const std::vector<Vec3> crossings{{-0.1875, 0.5, 1}, {-0.99995406666666531, -0.99989000000000083, 0.062553000000000969},
                                    {-1, -0.99997479857528337, 0.0625}, {-0.125, 0.5, 1},
                                    {-0.99995053333333184, -0.99989000000000083, 0.062553000000000969},
                                    {-1, -0.99997479857528337, 0.0625}};
  Box3 box;
  box.add({-0.37500005, 0.249999979, 0.81249992});
  box.add({-0.312500046, 0.312499983, 0.874999924});
  EXPECT_TRUE(hullMayMeetBox(crossings, box, 1e-9));
}

TEST(HullMayMeetBox, PrunesWhatTheHullPrunes) {
  // Boxes the exact hull keeps apart (convexHullVolume + mayIntersect): the
  // test without the hull must reject nearly all of them too, or the update
  // re-casts families for nothing; boxes far off, every one.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5), size(0.01, 0.3);
  const double margin = 4e-6;
  int apart = 0, prunedToo = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const std::vector<Vec3> points = randomStrip(random, trial % 3 == 0, trial % 2 ? 8 : 2);
    const double h = size(random);
    const Box3 box = boxAround({coordinate(random), coordinate(random), coordinate(random)}, {h, h, h});
    if (mayIntersect(convexHullVolume(points), box, margin)) continue;
    ++apart;
    prunedToo += !hullMayMeetBox(points, box, margin);
    EXPECT_FALSE(hullMayMeetBox(points, boxAround({5.0, 5.0, 5.0}, {h, h, h}), margin));
  }
  ASSERT_GT(apart, 200);
  EXPECT_GE(prunedToo, apart * 95 / 100) << prunedToo << " of " << apart;
}

TEST(HullMayMeetBox, NoPointsOrNonFiniteHoldEverything) {
  const Box3 box = boxAround({0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(hullMayMeetBox({}, box, 0.0));
  EXPECT_TRUE(hullMayMeetBox({{10, 10, 10}, {std::nan(""), 0, 0}}, box, 0.0));
}

}  // namespace
}  // namespace penumbra
