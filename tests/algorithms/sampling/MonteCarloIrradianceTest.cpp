#include "sampling/MonteCarloIrradiance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "SamplingTestScenes.h"
#include "irradiance/Lambert.h"

namespace penumbra {
namespace {

using testing::lightOverFloor;
using testing::rectangleZ;

double closedForm(const testing::TestScene& t, const Vec3& p, int receiver) {
  double e = 0.0;
  for (const Light& light : t.scene.lights)
    e += light.radiance *
         unoccludedPolygonFactor(p, t.frame.polygons[receiver].normal, light.polygon);
  return e;
}

TEST(MonteCarloIrradiance, MatchesTheUnoccludedClosedFormWithinThreeStandardErrors) {
  const auto t = lightOverFloor();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  const std::vector<Vec3> points = {
      {2.0, 2.0, 0.0}, {0.3, 0.2, 0.0}, {3.9, 2.5, 0.0}, {1.0, 3.7, 0.0}, {2.6, 1.1, 0.0}};
  std::uint64_t seed = 1;
  for (const Vec3& p : points) {
    const auto e = mc.estimate(p, 0, 1024, seed++);
    const double exact = closedForm(t, p, 0);
    SCOPED_TRACE(::testing::Message() << "p = " << p << " exact " << exact);
    EXPECT_GT(exact, 0.0);
    EXPECT_GT(e.standardError, 0.0);
    EXPECT_NEAR(e.mean, exact, 3.0 * e.standardError);
    EXPECT_LT(e.standardError, 0.02 * exact);
    EXPECT_GE(e.rays, 1024);
  }
}

TEST(MonteCarloIrradiance, StandardErrorShrinksAsOneOverSqrtN) {
  const auto t = lightOverFloor();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  const Vec3 p{0.7, 1.2, 0.0};
  // Average over seeds so the ratio is not one noisy draw.
  double se256 = 0.0, se4096 = 0.0;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    se256 += mc.estimate(p, 0, 256, seed).standardError;
    se4096 += mc.estimate(p, 0, 4096, 100 + seed).standardError;
  }
  const double ratio = se4096 / se256;  // sqrt(256 / 4096) = 0.25
  EXPECT_GT(ratio, 0.2);
  EXPECT_LT(ratio, 0.3);

  const auto precise = mc.estimate(p, 0, 65536, 7);
  EXPECT_NEAR(precise.mean, closedForm(t, p, 0), 3.0 * precise.standardError);
}

TEST(MonteCarloIrradiance, ABlockerBetweenLightAndPointCastsUmbra) {
  auto t = lightOverFloor();
  // A 2 x 2 m board at z = 1 over the middle of the floor, facing down.
  t.addPolygon(rectangleZ(1.0, 1.0, 3.0, 3.0, 1.0, /*up=*/false));
  t.finish();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  const auto umbra = mc.estimate({2.0, 2.0, 0.0}, 0, 256, 3);
  EXPECT_EQ(umbra.mean, 0.0);
  EXPECT_EQ(umbra.standardError, 0.0);
  // Far off to the side the board does not matter.
  const Vec3 lit{0.05, 3.95, 0.0};
  const auto e = mc.estimate(lit, 0, 4096, 4);
  EXPECT_GT(e.mean, 0.0);
  EXPECT_LT(e.mean, closedForm(t, lit, 0) + 3.0 * e.standardError);
}

TEST(MonteCarloIrradiance, PolygonsInTheLightsPlaneDoNotOccludeIt) {
  auto t = lightOverFloor();
  // A ceiling tile exactly where the light is (the luminaire's housing).
  t.addPolygon(rectangleZ(1.0, 1.0, 3.0, 3.0, 2.0, /*up=*/false));
  t.finish();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  const Vec3 p{1.3, 2.4, 0.0};
  const auto e = mc.estimate(p, 0, 4096, 5);
  EXPECT_NEAR(e.mean, closedForm(t, p, 0), 3.0 * e.standardError);
}

TEST(MonteCarloIrradiance, ALightBehindTheReceiverGivesNothing) {
  auto t = lightOverFloor();
  // A receiver facing down at z = 0.5: the light above is behind it.
  const int id = t.addPolygon(rectangleZ(0.0, 0.0, 1.0, 1.0, 0.5, /*up=*/false));
  t.finish();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  const auto e = mc.estimate({0.5, 0.5, 0.5}, id, 64, 1);
  EXPECT_EQ(e.mean, 0.0);
}

TEST(MonteCarloIrradiance, NonConvexOccluderIsTriangulatedWhole) {
  auto t = lightOverFloor();
  // An L-shaped board at z = 1 whose notch is over (2.5, 2.5): points under
  // the arms are in umbra, a point under the notch is not.
  t.addPolygon({{0.5, 0.5, 1.0}, {3.5, 0.5, 1.0}, {3.5, 2.0, 1.0}, {2.0, 2.0, 1.0},
                {2.0, 3.5, 1.0}, {0.5, 3.5, 1.0}});
  t.finish();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  EXPECT_EQ(mc.estimate({1.0, 1.0, 0.0}, 0, 256, 1).mean, 0.0);
  EXPECT_EQ(mc.estimate({1.2, 3.0, 0.0}, 0, 256, 1).mean, 0.0);
  EXPECT_GT(mc.estimate({3.8, 3.8, 0.0}, 0, 256, 1).mean, 0.0);
}

TEST(MonteCarloIrradiance, DeterministicPerSeedAndThreadSafe) {
  const auto t = lightOverFloor();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  const Vec3 p{1.0, 1.0, 0.0};
  const auto reference = mc.estimate(p, 0, 512, 42);
  std::vector<double> means(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < means.size(); ++i)
    threads.emplace_back([&, i] { means[i] = mc.estimate(p, 0, 512, 42).mean; });
  for (auto& th : threads) th.join();
  for (double m : means) EXPECT_EQ(m, reference.mean);
  EXPECT_NE(mc.estimate(p, 0, 512, 43).mean, reference.mean);
}

TEST(MonteCarloIrradiance, RejectsBadArguments) {
  const auto t = lightOverFloor();
  const MonteCarloIrradiance mc(t.scene, t.frame);
  EXPECT_THROW(mc.estimate({1, 1, 0}, 5, 16, 0), std::invalid_argument);
  EXPECT_THROW(mc.estimate({1, 1, 0}, 0, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace penumbra
