// EEE families: which are planar (their traces straight), and how a curved
// trace's vertices are placed.

#include <gtest/gtest.h>

#include <tuple>

#include "events/EeeCasting.h"
#include "events/PencilCasting.h"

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

/// A floor at z = −1 facing up, two triangles of one polygon.
struct Floor {
  Floor() {
    const Vec3 a{-5, -5, -1}, b{5, -5, -1}, c{5, 5, -1}, d{-5, 5, -1};
    const Vec3 up{0, 0, 1};
    for (const auto& [index, p, q, r] : {std::tuple{0, a, b, c}, std::tuple{1, a, c, d}}) {
      ExactTriangle t{0, index, toExact(p), toExact(q), toExact(r), p, q, r};
      t.planeNormal = up;
      t.planePoint = a;
      triangles.push_back(t);
    }
  }
  std::vector<const ExactTriangle*> all() const { return {&triangles[0], &triangles[1]}; }
  std::vector<ExactTriangle> triangles;
};

/// The distance from p to the family's line through it: the line through p
/// meeting E1 and E2 (where the planes through p and each meet), measured to
/// the light edge's line.
double offCurve(const EeeFamily& f, const Vec3& p) {
  auto d = [](const ExactPoint3& q) { return nearDoubles(q); };
  const Vec3 n1 = cross(d(f.a1) - p, d(f.b1) - p), n2 = cross(d(f.a2) - p, d(f.b2) - p);
  const Vec3 along = cross(n1, n2);
  const Vec3 l0 = d(f.lightFrom), l1 = d(f.lightTo);
  const Vec3 common = cross(along, l1 - l0);
  return std::fabs(dot(l0 - p, common)) / norm(common);
}

TEST(EeeCast, CurvedTraceVerticesAreDoublesOnTheCurve) {
  // A skew family (light edge along x, occluder edges along y and z) whose
  // lines reach the floor for t up to about 0.12: interior vertices
  // of its curved trace are rounded to doubles (no construction kept), and
  // every vertex lies on the curve to rounding.
  const EeeFamily f = family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.2, -1, 0.6}, {0.2, 1, 0.6}, {0.5, 0.1, -0.9},
                             {0.5, 0.1, 0.5});
  ASSERT_FALSE(eeeFamilyIsPlanar(f));
  const Floor floor;
  const ExactAffine lightPlane{0, 0, -1, 1};  // positive below the light
  const std::vector<std::pair<ExactFT, ExactFT>> whole{{ExactFT(0), ExactFT(1)}};
  EeeCastOptions options;
  options.roundCurvedVertices = true;
  const std::vector<ReceiverPiece> pieces = castEee(f, lightPlane, whole, floor.all(), options);
  ASSERT_GT(pieces.size(), 10u);
  // The light edge's first point plus a vector of doubles (the rounding is
  // done about it, at the scene's scale wherever the scene lies).
  auto doublesFromLight = [&](const ExactPoint3& p) {
    const ExactKernel::Vector_3 v = p - f.lightFrom;
    for (int i = 0; i < 3; ++i)
      if (!(v[i] == ExactFT(CGAL::to_double(CGAL::exact(v[i]))))) return false;
    return true;
  };
  std::size_t plain = 0;
  for (const ReceiverPiece& piece : pieces)
    for (const ExactPoint3* end : {&piece.a, &piece.b}) {
      plain += doublesFromLight(*end);
      EXPECT_LT(offCurve(f, nearDoubles(*end)), 1e-12);
      EXPECT_NEAR(CGAL::to_double(end->z()), -1.0, 1e-15);
    }
  EXPECT_GT(plain, pieces.size());  // most of the 2·size ends: all but the runs' outer ends
}

TEST(EeeCast, ARecastRunRoundsItsVerticesAlike) {
  // What the incremental update relies on: re-casting one run alone gives
  // the very points the whole cast gave it (equal exactly, rounded alike).
  const EeeFamily f = family({-0.5, 0.5, 1}, {0.5, 0.5, 1}, {0.2, -1, 0.6}, {0.2, 1, 0.6}, {0.5, 0.1, -0.9},
                             {0.5, 0.1, 0.5});
  const Floor floor;
  const ExactAffine lightPlane{0, 0, -1, 1};
  const std::vector<std::pair<ExactFT, ExactFT>> whole{{ExactFT(0), ExactFT(1)}};
  EeeCastOptions options;
  options.roundCurvedVertices = true;
  std::vector<int> runs;
  const std::vector<ReceiverPiece> all = castEee(f, lightPlane, whole, floor.all(), options, nullptr, {}, {}, &runs);
  ASSERT_EQ(runs.size(), all.size());
  const int chosen = runs[runs.size() / 2];
  std::vector<int> oneRuns;
  const std::vector<ReceiverPiece> one = castEee(f, lightPlane, whole, floor.all(), options, nullptr, {},
                                                 [&](int run) { return run == chosen; }, &oneRuns);
  std::vector<const ReceiverPiece*> expected;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (runs[i] == chosen) expected.push_back(&all[i]);
  ASSERT_EQ(one.size(), expected.size());
  ASSERT_FALSE(one.empty());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].receiverId, expected[i]->receiverId);
    EXPECT_TRUE(one[i].a == expected[i]->a && one[i].b == expected[i]->b) << "piece " << i;
  }
}

}  // namespace
}  // namespace penumbra
