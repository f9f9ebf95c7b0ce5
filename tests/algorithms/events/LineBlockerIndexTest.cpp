#include "events/LineBlockerIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace penumbra {
namespace {

ExactTriangle triangleOf(int id, const Vec3& a, const Vec3& b, const Vec3& c) {
  ExactTriangle t;
  t.polygonId = id;
  t.index = 0;
  t.a = toExact(a);
  t.b = toExact(b);
  t.c = toExact(c);
  t.da = a;
  t.db = b;
  t.dc = c;
  return t;
}

// Every triangle the exact ray meets is among the candidates, and the
// candidates are few: the index prunes, it does not just pass everything.
void expectCandidatesHoldEveryHit(const std::vector<ExactTriangle>& triangles, std::mt19937& random,
                                  double maximumShare) {
  std::vector<const ExactTriangle*> pointers;
  for (const ExactTriangle& t : triangles) pointers.push_back(&t);
  const LineBlockerIndex index(pointers);
  std::uniform_real_distribution<double> spread(-6.0, 6.0);
  std::uniform_int_distribution<std::size_t> pick(0, triangles.size() - 1);
  std::vector<int> candidates;
  std::size_t named = 0, hits = 0;
  const int rays = 1500;
  for (int r = 0; r < rays; ++r) {
    const Vec3 origin{spread(random), spread(random), spread(random)};
    // Aimed through a corner or an edge's midpoint of some triangle (grazing
    // hits the exact test accepts), or anywhere.
    const ExactTriangle& target = triangles[pick(random)];
    const ExactPoint3 through = r % 3 == 0   ? target.a
                                : r % 3 == 1 ? CGAL::midpoint(target.b, target.c)
                                             : toExact(Vec3{spread(random), spread(random), spread(random)});
    if (through == toExact(origin)) continue;
    const ExactKernel::Ray_3 ray(toExact(origin), through);
    const Vec3 direction = toVec3(through) - origin;
    index.candidates(origin, direction, candidates);
    named += candidates.size();
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const ExactTriangle& t = triangles[i];
      if (!CGAL::do_intersect(ray, ExactKernel::Triangle_3(t.a, t.b, t.c))) continue;
      ++hits;
      EXPECT_NE(std::find(candidates.begin(), candidates.end(), static_cast<int>(i)), candidates.end())
          << "ray " << r << " meets triangle " << i << " not named";
    }
    std::vector<int> sorted = candidates;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a triangle named twice";
  }
  EXPECT_GT(hits, static_cast<std::size_t>(rays / 3));
  EXPECT_LT(static_cast<double>(named) / rays, maximumShare * static_cast<double>(triangles.size()));
}

TEST(LineBlockerIndex, NamesEveryTriangleARayMeetsAndFewOthers) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> spread(-5.0, 5.0), small(-0.3, 0.3);
  std::vector<ExactTriangle> triangles;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 c{spread(random), spread(random), spread(random)};
    triangles.push_back(triangleOf(i, c + Vec3{small(random), small(random), small(random)},
                                   c + Vec3{small(random), small(random), small(random)},
                                   c + Vec3{small(random), small(random), small(random)}));
  }
  expectCandidatesHoldEveryHit(triangles, random, 0.15);
}

TEST(LineBlockerIndex, FlatSetsAndAxisParallelRaysAreCovered) {
  // All triangles in the plane z = 0 (a floor of tiles): a flat box; rays
  // along the axes and in the plane itself.
  std::mt19937 random(5);
  std::vector<ExactTriangle> triangles;
  int id = 0;
  for (int i = -5; i < 5; ++i)
    for (int j = -5; j < 5; ++j) {
      triangles.push_back(triangleOf(id++, {double(i), double(j), 0}, {i + 1.0, double(j), 0}, {i + 1.0, j + 1.0, 0}));
      triangles.push_back(triangleOf(id++, {double(i), double(j), 0}, {i + 1.0, j + 1.0, 0}, {double(i), j + 1.0, 0}));
    }
  expectCandidatesHoldEveryHit(triangles, random, 0.5);
  std::vector<const ExactTriangle*> pointers;
  for (const ExactTriangle& t : triangles) pointers.push_back(&t);
  const LineBlockerIndex index(pointers);
  std::vector<int> candidates;
  index.candidates({0.5, 0.5, 3}, {0, 0, -1}, candidates);  // straight down onto tile (0, 0)
  EXPECT_GE(candidates.size(), 2u);
  EXPECT_LE(candidates.size(), 40u);
  const int first = 2 * (5 * 10 + 5);  // the two triangles of tile (0, 0)
  EXPECT_NE(std::find(candidates.begin(), candidates.end(), first), candidates.end());
  EXPECT_NE(std::find(candidates.begin(), candidates.end(), first + 1), candidates.end());
  index.candidates({0.5, 0.5, 3}, {0, 0, 1}, candidates);  // away from the floor
  EXPECT_TRUE(candidates.empty());
}

}  // namespace
}  // namespace penumbra
