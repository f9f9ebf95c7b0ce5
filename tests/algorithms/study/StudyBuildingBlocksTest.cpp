// The pieces of the accuracy study: error statistics, the Pareto front, the
// triangle locator, the uniform mesh and the point sets.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "scene/PolygonPlane.h"
#include "study/ErrorStatistics.h"
#include "study/ParetoFront.h"
#include "study/StudyPoints.h"
#include "study/TriangleLocator.h"
#include "study/UniformMesh.h"

namespace penumbra::study {
namespace {

FrameGeometry unitSquareFrame() {
  FrameGeometry frame;
  frame.polygons.push_back(makeScenePolygon(0, {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}}));
  return frame;
}

TEST(ErrorStatistics, MaxMeanAndNearestRankPercentileRelativeToTheScale) {
  std::vector<double> exact(101, 10.0), estimate(101, 10.0);
  for (int i = 0; i < 100; ++i) estimate[static_cast<std::size_t>(i)] += 0.01 * (i + 1);  // errors 0.01 .. 1.00
  estimate[100] = std::nan("");
  const ErrorStatistics s = relativeErrors(estimate, exact, 2.0);
  EXPECT_EQ(s.points, 100);
  EXPECT_EQ(s.nonFinite, 1);
  EXPECT_DOUBLE_EQ(s.max, 0.5);
  EXPECT_DOUBLE_EQ(s.p99, 0.495);  // rank ceil(0.99 * 100) = 99 of 100 sorted: error 0.99
  EXPECT_NEAR(s.mean, 50.5 * 0.01 / 2.0, 1e-12);
  EXPECT_THROW(relativeErrors({1.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(relativeErrors({1.0}, {1.0}, 0.0), std::invalid_argument);
}

TEST(ParetoFront, KeepsThePointsNothingBeatsInTimeAndError) {
  const std::vector<TimeErrorPoint> points = {{1.0, 0.5}, {2.0, 0.6}, {2.0, 0.1}, {0.5, 0.9}, {3.0, 0.1}, {4.0, 0.0}};
  EXPECT_EQ(paretoFront(points), (std::vector<int>{3, 0, 2, 5}));
}

TEST(TriangleLocator, InterpolatesALinearFunctionExactlyAndRefusesPointsOutside) {
  const FrameGeometry frame = unitSquareFrame();
  auto linear = [](const Vec3& p, int) { return 1.0 + 2.0 * p.x - 3.0 * p.y; };
  const UniformMesh mesh = buildUniformMesh(frame, 0.3, linear);
  ASSERT_FALSE(mesh.triangles.empty());
  const TriangleLocator locator(frame, mesh.triangles);
  for (const StudyPoint& p : randomPointsOnPolygons(frame, 200, 7))
    EXPECT_NEAR(locator.interpolate(p.position, 0), linear(p.position, 0), 1e-12);
  EXPECT_TRUE(std::isnan(locator.interpolate({2.5, 0.5, 0.0}, 0)));
  EXPECT_TRUE(std::isnan(locator.interpolate({1.0, 0.5, 0.0}, 1)));  // no such polygon
}

TEST(UniformMesh, SplitsEachEarTriangleByTheSpacingAndEvaluatesEachVertexOnce) {
  const FrameGeometry frame = unitSquareFrame();
  long long calls = 0;
  // Ears of the 2 x 1 rectangle have a longest edge sqrt(5) = 2.236: k = 3 at 0.8 m.
  const UniformMesh mesh = buildUniformMesh(frame, 0.8, [&](const Vec3&, int) { ++calls; return 1.0; });
  EXPECT_EQ(mesh.triangles.size(), 2u * 9u);
  EXPECT_EQ(mesh.vertexEvaluations, 2 * 10);
  EXPECT_EQ(calls, mesh.vertexEvaluations);
  double area = 0.0;
  for (const LitTriangle& t : mesh.triangles)
    area += 0.5 * norm(cross(t.corners[1] - t.corners[0], t.corners[2] - t.corners[0]));
  EXPECT_NEAR(area, 2.0, 1e-12);
  EXPECT_THROW(buildUniformMesh(frame, 0.0, [](const Vec3&, int) { return 0.0; }), std::invalid_argument);
}

TEST(StudyPoints, RandomPointsLieOnTheirPolygonAndRepeatForASeed) {
  const FrameGeometry frame = unitSquareFrame();
  const auto a = randomPointsOnPolygons(frame, 500, 3);
  const auto b = randomPointsOnPolygons(frame, 500, 3);
  ASSERT_EQ(a.size(), 500u);
  int leftHalf = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_GE(a[i].position.x, 0.0);
    EXPECT_LE(a[i].position.x, 2.0);
    EXPECT_GE(a[i].position.y, 0.0);
    EXPECT_LE(a[i].position.y, 1.0);
    EXPECT_EQ(a[i].position.z, 0.0);
    leftHalf += a[i].position.x < 1.0;
  }
  EXPECT_NEAR(leftHalf, 250, 50);  // uniform by area
}

TEST(StudyPoints, BoundaryPointsLieNearEdgesBetweenDifferentFaces) {
  const FrameGeometry frame = unitSquareFrame();
  // Two faces of the rectangle: x < 1 (face 0) and x > 1 (face 1).
  std::vector<LitTriangle> mesh(4);
  mesh[0].corners = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{1, 1, 0}};
  mesh[1].corners = {Vec3{0, 0, 0}, Vec3{1, 1, 0}, Vec3{0, 1, 0}};
  mesh[2].corners = {Vec3{1, 0, 0}, Vec3{2, 0, 0}, Vec3{2, 1, 0}};
  mesh[3].corners = {Vec3{1, 0, 0}, Vec3{2, 1, 0}, Vec3{1, 1, 0}};
  for (int i = 0; i < 4; ++i) {
    mesh[static_cast<std::size_t>(i)].polygonId = 0;
    mesh[static_cast<std::size_t>(i)].frameFaceId = i / 2;
  }
  const auto points = pointsNearDiscontinuityEdges(frame, mesh, 300, 0.05, 11);
  ASSERT_EQ(points.size(), 300u);
  int right = 0;
  for (const StudyPoint& p : points) {
    EXPECT_LE(std::abs(p.position.x - 1.0), 0.05 + 1e-12);  // only x = 1 separates two faces
    EXPECT_GE(std::abs(p.position.x - 1.0), 0.05 * 0.05 - 1e-12);
    right += p.position.x > 1.0;
  }
  EXPECT_NEAR(right, 150, 40);
  EXPECT_EQ(meshVertices(mesh).size(), 6u);
  EXPECT_EQ(sampleOf(meshVertices(mesh), 4, 1).size(), 4u);
}

}  // namespace
}  // namespace penumbra::study
