// RigidScaleTransform against hand-computed values: the contract's order
// (scale about the pivot, rotate about the pivot, translate), the default
// pivot (bounding-box centre, not the mean), the rotate-local pivot.

#include <gtest/gtest.h>

#include "scene/Scene.h"

namespace penumbra {
namespace {

void expectNear(const std::vector<Vec3>& actual, const std::vector<Vec3>& expected, double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(actual[i][c], expected[i][c], tolerance) << "point " << i << " coordinate " << c;
}

const std::vector<Vec3> kSquare = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};

TEST(TransformTest, DefaultIsIdentity) {
  RigidScaleTransform t;
  EXPECT_TRUE(t.isIdentity());
  EXPECT_EQ(t.apply(kSquare), kSquare);
  t.rotationDegrees = 360;
  EXPECT_TRUE(t.isIdentity());
}

TEST(TransformTest, AnyMemberMakesItNonIdentity) {
  RigidScaleTransform scaled;
  scaled.scale = {1, 1, 2};
  RigidScaleTransform turned;
  turned.rotationDegrees = 15;
  RigidScaleTransform moved;
  moved.translate = {0, 0, 1e-9};
  EXPECT_FALSE(scaled.isIdentity());
  EXPECT_FALSE(turned.isIdentity());
  EXPECT_FALSE(moved.isIdentity());
}

TEST(TransformTest, TranslateOnly) {
  RigidScaleTransform t;
  t.translate = {1, -2, 0.5};
  EXPECT_EQ(t.apply(kSquare),
            (std::vector<Vec3>{{1, -2, 0.5}, {3, -2, 0.5}, {3, 0, 0.5}, {1, 0, 0.5}}));
}

TEST(TransformTest, ScaleAboutBoundingBoxCentreNotMean) {
  // Mean (1.25, 0.5, 0); bounding-box centre (2, 1, 0).
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {4, 0, 0}, {0, 2, 0}};
  RigidScaleTransform t;
  t.scale = {2, 2, 2};
  EXPECT_EQ(t.apply(points), (std::vector<Vec3>{{-2, -1, 0}, {0, -1, 0}, {6, -1, 0}, {-2, 3, 0}}));
}

TEST(TransformTest, ScaleAboutExplicitPivot) {
  RigidScaleTransform t;
  t.scale = {3, 3, 3};
  t.pivot = Vec3{2, 2, 0};
  EXPECT_EQ(t.apply(kSquare), (std::vector<Vec3>{{-4, -4, 0}, {2, -4, 0}, {2, 2, 0}, {-4, 2, 0}}));
}

TEST(TransformTest, PerAxisScale) {
  RigidScaleTransform t;
  t.scale = {1, 2, 3};
  t.pivot = Vec3{0, 0, 0};
  EXPECT_EQ(t.apply({{1, 1, 1}, {-1, 2, -3}}), (std::vector<Vec3>{{1, 2, 3}, {-1, 4, -9}}));
}

TEST(TransformTest, QuarterTurnAboutDefaultPivotIsExact) {
  // About the centre (1, 1, 0): each corner moves to the next one.
  RigidScaleTransform t;
  t.rotationDegrees = 90;
  EXPECT_EQ(t.apply(kSquare), (std::vector<Vec3>{{2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 0}}));
}

TEST(TransformTest, RotationIsRightHanded) {
  RigidScaleTransform aboutZ;
  aboutZ.rotationDegrees = 90;
  aboutZ.pivot = Vec3{0, 0, 0};
  RigidScaleTransform aboutX;
  aboutX.rotationAxis = {1, 0, 0};
  aboutX.rotationDegrees = 90;
  aboutX.pivot = Vec3{0, 0, 0};
  EXPECT_EQ(aboutZ.apply({{1, 0, 0}}), (std::vector<Vec3>{{0, 1, 0}}));
  EXPECT_EQ(aboutX.apply({{0, 1, 0}}), (std::vector<Vec3>{{0, 0, 1}}));
}

TEST(TransformTest, NegativeDegreesTurnTheOtherWay) {
  RigidScaleTransform t;
  t.rotationDegrees = -90;
  t.pivot = Vec3{0, 0, 0};
  EXPECT_EQ(t.apply({{1, 0, 0}}), (std::vector<Vec3>{{0, -1, 0}}));
}

TEST(TransformTest, AxisNeedNotBeUnitLength) {
  RigidScaleTransform t;
  t.rotationAxis = {0, 0, 7};
  t.rotationDegrees = 30;
  t.pivot = Vec3{0, 0, 0};
  const double c = std::sqrt(3.0) / 2;
  expectNear(t.apply({{1, 0, 0}, {0, 1, 5}}), {{c, 0.5, 0}, {-0.5, c, 5}}, 1e-15);
}

TEST(TransformTest, RodriguesAboutTheDiagonal) {
  // 120° about (1,1,1) cycles the axes: x -> y -> z -> x.
  RigidScaleTransform t;
  t.rotationAxis = {1, 1, 1};
  t.rotationDegrees = 120;
  t.pivot = Vec3{0, 0, 0};
  expectNear(t.apply({{1, 0, 0}, {0, 1, 0}, {0, 0, 2}}), {{0, 1, 0}, {0, 0, 1}, {2, 0, 0}}, 1e-15);
}

TEST(TransformTest, RotationAboutAnOffsetPivot) {
  RigidScaleTransform t;
  t.rotationAxis = {0, 1, 0};
  t.rotationDegrees = 180;
  t.pivot = Vec3{1, 5, 1};
  EXPECT_EQ(t.apply({{0, 0, 0}, {3, 2, 1}}), (std::vector<Vec3>{{2, 0, 2}, {-1, 2, 1}}));
}

TEST(TransformTest, OrderIsScaleRotateTranslate) {
  // (1,0,0) -> scale 2 -> (2,0,0) -> 90° about z -> (0,2,0) -> up 1.
  RigidScaleTransform t;
  t.scale = {2, 2, 2};
  t.rotationDegrees = 90;
  t.translate = {0, 0, 1};
  t.pivot = Vec3{0, 0, 0};
  EXPECT_EQ(t.apply({{1, 0, 0}}), (std::vector<Vec3>{{0, 2, 1}}));
}

TEST(TransformTest, RotatePivotWinsForTheRotationOnly) {
  // Scale 2 about the origin: (1,0,0) -> (2,0,0); then 90° about (1,0,0):
  // (2,0,0) -> (1,1,0). With one pivot for both it would be (0,2,0) or (1,0,0).
  RigidScaleTransform t;
  t.scale = {2, 2, 2};
  t.rotationDegrees = 90;
  t.pivot = Vec3{0, 0, 0};
  t.rotationPivot = Vec3{1, 0, 0};
  EXPECT_EQ(t.apply({{1, 0, 0}}), (std::vector<Vec3>{{1, 1, 0}}));
}

TEST(TransformTest, RotatePivotWithDefaultScalePivot) {
  // Scale 2 about the box centre (1,1,0), then 180° about the origin.
  RigidScaleTransform t;
  t.scale = {2, 2, 2};
  t.rotationDegrees = 180;
  t.rotationPivot = Vec3{0, 0, 0};
  EXPECT_EQ(t.apply(kSquare), (std::vector<Vec3>{{1, 1, 0}, {-3, 1, 0}, {-3, -3, 0}, {1, -3, 0}}));
}

TEST(TransformTest, EmptyInputStaysEmpty) {
  RigidScaleTransform t;
  t.scale = {2, 2, 2};
  EXPECT_TRUE(t.apply({}).empty());
}

}  // namespace
}  // namespace penumbra
