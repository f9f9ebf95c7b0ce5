// EV pencils against hand-computed shadow boundaries: a square light at z = 1,
// a square occluder at z = 0.5, a floor at z = 0.

#include <gtest/gtest.h>

#include "events/PencilCasting.h"

namespace penumbra {
namespace {

ExactTriangle triangle(int polygon, int index, Vec3 a, Vec3 b, Vec3 c) {
  return {polygon, index, toExact(a), toExact(b), toExact(c), a, b, c};
}

// Floor (polygon 0, facing up) and occluder square (polygon 1, facing up).
struct FloorAndOccluder {
  std::vector<ExactTriangle> triangles{
      triangle(0, 0, {-3, -3, 0}, {3, -3, 0}, {3, 3, 0}),
      triangle(0, 1, {-3, -3, 0}, {3, 3, 0}, {-3, 3, 0}),
      triangle(1, 0, {-0.2, -0.2, 0.5}, {0.2, -0.2, 0.5}, {0.2, 0.2, 0.5}),
      triangle(1, 1, {-0.2, -0.2, 0.5}, {0.2, 0.2, 0.5}, {-0.2, 0.2, 0.5}),
  };
  std::vector<const ExactTriangle*> all() const {
    std::vector<const ExactTriangle*> out;
    for (const auto& t : triangles) out.push_back(&t);
    return out;
  }
};

TEST(PencilCasting, LightVertexThroughOccluderEdgeHitsFloorAtProjection) {
  const FloorAndOccluder setup;
  Pencil pencil;
  pencil.apex = toExact({-0.5, -0.5, 1.0});  // light vertex
  pencil.from = toExact({0.2, -0.2, 0.5});   // occluder edge x = 0.2
  pencil.to = toExact({0.2, 0.2, 0.5});
  pencil.light = Pencil::Light::AtApex;
  const auto result = castPencil(pencil, setup.all());
  ASSERT_EQ(result.pieces.size(), 1u);
  const auto& piece = result.pieces[0];
  EXPECT_EQ(piece.receiverId, 0);
  // Hit = 2 E − V (exactly, from the double inputs): x = 0.9, y from 0.1 to 0.9.
  auto reflect = [&](const ExactPoint3& e) {
    return ExactPoint3(2 * e.x() - pencil.apex.x(), 2 * e.y() - pencil.apex.y(), 2 * e.z() - pencil.apex.z());
  };
  const ExactPoint3 a = reflect(pencil.from), b = reflect(pencil.to);
  EXPECT_TRUE((piece.a == a && piece.b == b) || (piece.a == b && piece.b == a))
      << toVec3(piece.a) << " " << toVec3(piece.b);
  EXPECT_FALSE(result.intersections.empty());
}

TEST(PencilCasting, LineBlockedBeforeTheGeneratorCastsNothing) {
  FloorAndOccluder setup;
  // A blocker between the light vertex and the edge hides the whole pencil.
  setup.triangles.push_back(triangle(2, 0, {-1, -1, 0.75}, {1, -1, 0.75}, {1, 1, 0.75}));
  setup.triangles.push_back(triangle(2, 1, {-1, -1, 0.75}, {1, 1, 0.75}, {-1, 1, 0.75}));
  Pencil pencil;
  pencil.apex = toExact({-0.5, -0.5, 1.0});
  pencil.from = toExact({0.2, -0.2, 0.5});
  pencil.to = toExact({0.2, 0.2, 0.5});
  EXPECT_TRUE(castPencil(pencil, setup.all()).pieces.empty());
}

TEST(PencilCasting, PartlyBlockedPencilKeepsTheVisiblePart) {
  FloorAndOccluder setup;
  // A strip at z = 0.75 covering y < 0 between the light vertex and the edge.
  setup.triangles.push_back(triangle(2, 0, {-1, -1, 0.75}, {1, -1, 0.75}, {1, -0.35, 0.75}));
  setup.triangles.push_back(triangle(2, 1, {-1, -1, 0.75}, {1, -0.35, 0.75}, {-1, -0.35, 0.75}));
  Pencil pencil;
  pencil.apex = toExact({-0.5, -0.5, 1.0});
  pencil.from = toExact({0.2, -0.2, 0.5});
  pencil.to = toExact({0.2, 0.2, 0.5});
  const auto result = castPencil(pencil, setup.all());
  ASSERT_EQ(result.pieces.size(), 1u);
  // Line V + s (X − V) crosses z = 0.75 at s = 1/2: y = −0.5 + (y_X + 0.5)/2 ≥ −0.35 ⇔ y_X ≥ −0.2,
  // i.e. the strip ends exactly where the pencil begins: nothing is cut.
  // Move the strip so it hides y_X < 0: its edge at y = −0.25.
  setup.triangles.resize(4);
  setup.triangles.push_back(triangle(2, 0, {-1, -1, 0.75}, {1, -1, 0.75}, {1, -0.25, 0.75}));
  setup.triangles.push_back(triangle(2, 1, {-1, -1, 0.75}, {1, -0.25, 0.75}, {-1, -0.25, 0.75}));
  const auto cut = castPencil(pencil, setup.all());
  ASSERT_EQ(cut.pieces.size(), 1u);
  const Vec3 a = toVec3(cut.pieces[0].a), b = toVec3(cut.pieces[0].b);
  EXPECT_DOUBLE_EQ(std::min(a.y, b.y), 0.5);  // 2·0 + 0.5, from y_X = 0
  EXPECT_DOUBLE_EQ(std::max(a.y, b.y), 0.9);
}

TEST(PencilCasting, LightEdgeThroughOccluderVertex) {
  const FloorAndOccluder setup;
  Pencil pencil;
  pencil.apex = toExact({0.2, 0.2, 0.5});  // occluder vertex
  pencil.from = toExact({-0.5, -0.5, 1.0});  // light edge y = −0.5
  pencil.to = toExact({0.5, -0.5, 1.0});
  pencil.light = Pencil::Light::AtParameter;
  const auto result = castPencil(pencil, setup.all());
  ASSERT_EQ(result.pieces.size(), 1u);
  // Hit = 2 W − L(t): y = 0.9, x from −0.1 to 0.9.
  const Vec3 a = toVec3(result.pieces[0].a), b = toVec3(result.pieces[0].b);
  EXPECT_DOUBLE_EQ(a.y, 0.9);
  EXPECT_DOUBLE_EQ(b.y, 0.9);
  EXPECT_DOUBLE_EQ(std::min(a.x, b.x), -0.1);
  EXPECT_DOUBLE_EQ(std::max(a.x, b.x), 0.9);
}

TEST(PencilCasting, BackFacingReceiverBlocksButReceivesNothing) {
  FloorAndOccluder setup;
  // Floor flipped: facing down, away from the light.
  setup.triangles[0] = triangle(0, 0, {-3, -3, 0}, {3, 3, 0}, {3, -3, 0});
  setup.triangles[1] = triangle(0, 1, {-3, -3, 0}, {-3, 3, 0}, {3, 3, 0});
  Pencil pencil;
  pencil.apex = toExact({-0.5, -0.5, 1.0});
  pencil.from = toExact({0.2, -0.2, 0.5});
  pencil.to = toExact({0.2, 0.2, 0.5});
  EXPECT_TRUE(castPencil(pencil, setup.all()).pieces.empty());
}

}  // namespace
}  // namespace penumbra
