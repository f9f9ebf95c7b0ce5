#include <gtest/gtest.h>

#include <random>

#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"

namespace penumbra {
namespace {

// Where the filter names a sign it is the exact one; it names one for most
// points clear of the plane, and none for points exactly on it.
TEST(PlaneSignFilter, AgreesWithTheExactSignWhereverItDecides) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> spread(-10.0, 10.0), unit(0.0, 1.0);
  int decided = 0, total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    // A plane through constructed points (lazy values with wide DAGs), far
    // from the origin half the time (the scene translated by 1e3 m).
    const Vec3 offset = trial % 2 == 0 ? Vec3{1e3, -1e3, 1e3} : Vec3{0, 0, 0};
    auto point = [&] { return toExact(offset + Vec3{spread(random), spread(random), spread(random)}); };
    const ExactPoint3 a = point(), b = CGAL::midpoint(point(), point()), c = point() + (point() - a) / 3;
    const ExactPlane3 plane(a, b, c);
    const PlaneSignFilter filter(plane);
    for (int k = 0; k < 40; ++k) {
      const Vec3 p = k % 4 == 0 ? toVec3(lerp(a, b, ExactFT(unit(random))))  // a hair off or on the plane
                                : offset + Vec3{spread(random), spread(random), spread(random)};
      const CGAL::Sign exact = CGAL::sign(plane.a() * p.x + plane.b() * p.y + plane.c() * p.z + plane.d());
      const auto sign = filter.at(p);
      ++total;
      if (!sign) continue;
      ++decided;
      ASSERT_EQ(*sign, exact) << "trial " << trial << " point " << k;
    }
  }
  EXPECT_GT(decided, total / 2);
  // Exactly on the plane: never decided.
  const ExactPlane3 floor(ExactPoint3(0, 0, 0), ExactPoint3(1, 0, 0), ExactPoint3(0, 1, 0));
  EXPECT_FALSE(PlaneSignFilter(floor).at({0.3, 0.7, 0}));
  const auto tiny = PlaneSignFilter(floor).at({0.3, 0.7, 1e-300});
  EXPECT_TRUE(!tiny || *tiny == CGAL::POSITIVE);
  EXPECT_EQ(*PlaneSignFilter(floor).at({0.3, 0.7, 1e-3}), CGAL::POSITIVE);
}

TEST(NearDoubles, StayWithinAHairOfTheExactValueWithoutAskingForIt) {
  const ExactPoint3 a(0.1, -0.2, 3), b(0.3, 0.2, 3);
  const ExactPoint3 m = CGAL::midpoint(a, b);  // x = 0.2, y = 0 (a coordinate the interval cannot bound relatively)
  const Vec3 near = nearDoubles(m);
  EXPECT_NEAR(near.x, 0.2, 1e-12 * 3);
  EXPECT_NEAR(near.y, 0.0, 1e-12 * 3);
  EXPECT_NEAR(near.z, 3.0, 1e-12 * 3);
  const ExactVector3 v = CGAL::cross_product(b - a, m - ExactPoint3(0, 0, 0));
  const Vec3 exact = toVec3(ExactPoint3(CGAL::ORIGIN) + v);
  const Vec3 fast = nearDoubles(v);
  EXPECT_NEAR(fast.x, exact.x, 1e-12 * maxAbs(exact));
  EXPECT_NEAR(fast.y, exact.y, 1e-12 * maxAbs(exact));
  EXPECT_NEAR(fast.z, exact.z, 1e-12 * maxAbs(exact));
}

}  // namespace
}  // namespace penumbra
