#include "sampling/SensorGrid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "SamplingTestScenes.h"

namespace penumbra {
namespace {

using testing::makePolygon;
using testing::rectangleZ;

TEST(SensorGrid, En12464Spacing) {
  EXPECT_NEAR(en12464GridSpacing(1.0), 0.2, 1e-15);
  EXPECT_NEAR(en12464GridSpacing(10.0), 1.0, 1e-14);
  EXPECT_NEAR(en12464GridSpacing(5.0), 0.2 * std::pow(5.0, std::log10(5.0)), 1e-15);
  EXPECT_EQ(en12464GridSpacing(1e6), 10.0);
  EXPECT_THROW(en12464GridSpacing(0.0), std::invalid_argument);
}

TEST(SensorGrid, RectangleFloorGetsCellCentresAlongXAndY) {
  const auto floor = makePolygon(3, rectangleZ(0.0, 0.0, 5.0, 4.0, 0.0, true));
  const auto grid = layoutSensorGrid(floor);
  // d = 5 m: p = 0.2 * 5^log10(5) = 0.6160 m; 9 x 7 cells.
  EXPECT_NEAR(grid.spacing, 0.61601, 1e-5);
  EXPECT_EQ(grid.columns, 9);
  EXPECT_EQ(grid.rows, 7);
  ASSERT_EQ(grid.points.size(), 63u);
  EXPECT_EQ(grid.polygonId, 3);
  EXPECT_NEAR(grid.u.x, 1.0, 1e-15);
  EXPECT_NEAR(grid.v.y, 1.0, 1e-15);
  const auto& first = grid.points.front();
  EXPECT_NEAR(first.position.x, 5.0 / 18, 1e-12);
  EXPECT_NEAR(first.position.y, 4.0 / 14, 1e-12);
  EXPECT_EQ(first.position.z, 0.0);
  const auto& last = grid.points.back();
  EXPECT_EQ(last.column, 8);
  EXPECT_EQ(last.row, 6);
  EXPECT_EQ(grid.cellIndex(last), 62);
}

TEST(SensorGrid, GivenSpacingAndNonConvexPolygonKeepOnlyInsidePoints) {
  // L shape: 2 x 2 square minus its upper-right 1 x 1 quarter.
  const auto l = makePolygon(0, {{0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}});
  const auto grid = layoutSensorGrid(l, 0.5);
  EXPECT_EQ(grid.columns, 4);
  EXPECT_EQ(grid.rows, 4);
  EXPECT_EQ(grid.points.size(), 12u);
  for (const auto& p : grid.points) {
    EXPECT_FALSE(p.position.x > 1.0 && p.position.y > 1.0);
    EXPECT_EQ(p.position.z, 1.0);
  }
}

TEST(SensorGrid, WallGridHasUpAlongV) {
  // A wall in the plane y = 0 facing +y.
  const auto wall = makePolygon(0, {{0, 0, 0}, {0, 0, 3}, {4, 0, 3}, {4, 0, 0}});
  ASSERT_NEAR(wall.normal.y, 1.0, 1e-15);
  const auto grid = layoutSensorGrid(wall);
  EXPECT_NEAR(grid.v.z, 1.0, 1e-15);
  EXPECT_NEAR(dot(cross(grid.u, grid.v), wall.normal), 1.0, 1e-15);
  for (const auto& p : grid.points) EXPECT_NEAR(p.position.y, 0.0, 1e-15);
}

TEST(SensorGrid, DefaultPolygonsAreFloorAndDeskTop) {
  testing::TestScene t;
  t.scene.objects.resize(3);
  t.scene.objects[0].name = "room";
  t.scene.objects[1].name = "Desk";
  t.scene.objects[2].name = "rug";
  const int floor = t.addPolygon(rectangleZ(0, 0, 5, 4, 0, true), 0);
  t.addPolygon(rectangleZ(0, 0, 5, 4, 3, false), 0);             // ceiling
  const int top = t.addPolygon(rectangleZ(1, 1, 2, 2, 0.75, true), 1);
  t.addPolygon(rectangleZ(1, 1, 2, 2, 0.72, false), 1);          // underside
  t.addPolygon(rectangleZ(1, 1, 1.1, 1.1, 0.72, true), 1);       // a leg top
  t.addPolygon(rectangleZ(3, 3, 4, 4, 0.01, true), 2);           // rug on the floor
  t.finish();
  EXPECT_EQ(defaultSensorPolygons(t.scene, t.frame), (std::vector<int>{floor, top}));
}

}  // namespace
}  // namespace penumbra

namespace penumbra {
namespace {

TEST(SensorGrid, RefusesGridsBeyondTheCellLimit) {
  const auto floor = testing::makePolygon(7, testing::rectangleZ(0.0, 0.0, 5.0, 4.0, 0.0, true));
  try {
    layoutSensorGrid(floor, 1e-4);
    FAIL() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("polygon 7"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(layoutSensorGrid(floor, 0.5, 80));
  EXPECT_THROW(layoutSensorGrid(floor, 0.5, 79), std::length_error);
}

}  // namespace
}  // namespace penumbra
