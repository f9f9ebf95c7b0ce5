// The probe points CSV (contract §2): reading, the on-polygon check with its
// tolerance, and the 17-digit result format.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scene/ProbePoints.h"
#include "scene/SceneError.h"

namespace penumbra {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "penumbra_probe_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The PointsError message for reading `text`, or "" (with a failure).
std::string readError(const std::string& name, const std::string& text) {
  const std::string path = writeFile(name, text);
  try {
    readProbePoints(path);
    ADD_FAILURE() << "no PointsError for " << name;
  } catch (const PointsError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message.substr(path.size() + 2);
  }
  return {};
}

// An L-shaped polygon in z = 0 (PolygonId 0) and a unit square on x = 5
// facing +x (PolygonId 1).
FrameGeometry testFrame() {
  FrameGeometry frame;
  ScenePolygon ell;
  ell.id = 0;
  ell.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  ell.normal = {0, 0, 1};
  ell.centroid = {1, 1, 0};
  ScenePolygon wall;
  wall.id = 1;
  wall.vertices = {{5, 0, 0}, {5, 1, 0}, {5, 1, 1}, {5, 0, 1}};
  wall.normal = {1, 0, 0};
  wall.centroid = {5, 0.5, 0.5};
  frame.polygons = {ell, wall};
  return frame;
}

constexpr double kSize = 10.0;  // tolerance 1e-5

std::string validateError(const Vec3& p, int polygonId) {
  try {
    validateProbePoints({{p, polygonId, 7}}, testFrame(), kSize, "pts.csv");
    ADD_FAILURE() << "no PointsError for " << p;
  } catch (const PointsError& e) {
    return e.what();
  }
  return {};
}

TEST(ProbePoints, ReadsRowsTrimmingSpacesAndCarriageReturns) {
  const std::string path =
      writeFile("good.csv", "x, y ,z,polygon_id\r\n0.5,0.25,0,0\r\n\r\n 5 ,0.5,\t0.5, +1 \r\n-1e-3,2.5E1,0,3\n");
  const std::vector<ProbePoint> points = readProbePoints(path);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].position, Vec3(0.5, 0.25, 0));
  EXPECT_EQ(points[0].polygonId, 0);
  EXPECT_EQ(points[0].row, 1);
  EXPECT_EQ(points[1].position, Vec3(5, 0.5, 0.5));
  EXPECT_EQ(points[1].polygonId, 1);
  EXPECT_EQ(points[1].row, 3);  // the blank line still counts
  EXPECT_EQ(points[2].position, Vec3(-0.001, 25, 0));
  EXPECT_EQ(points[2].polygonId, 3);
}

TEST(ProbePoints, MissingFile) {
  const std::string path = ::testing::TempDir() + "penumbra_probe_absent.csv";
  try {
    readProbePoints(path);
    ADD_FAILURE() << "no PointsError";
  } catch (const PointsError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": points file not found");
  }
}

TEST(ProbePoints, EmptyFile) {
  EXPECT_EQ(readError("empty.csv", ""), "empty file (expected the header 'x,y,z,polygon_id')");
}

TEST(ProbePoints, HeaderWithoutPoints) {
  EXPECT_EQ(readError("header-only.csv", "x,y,z,polygon_id\n"), "no points after the header");
}

TEST(ProbePoints, BadHeader) {
  EXPECT_EQ(readError("header.csv", "x,y,z,id\n1,2,3,0\n"),
            "bad header 'x,y,z,id' (expected 'x,y,z,polygon_id')");
}

TEST(ProbePoints, WrongColumnCount) {
  EXPECT_EQ(readError("columns.csv", "x,y,z,polygon_id\n1,2,3,0\n1,2,3\n"),
            "row 2: expected 4 columns (x,y,z,polygon_id), found 3");
}

TEST(ProbePoints, UnparsableNumber) {
  EXPECT_EQ(readError("number.csv", "x,y,z,polygon_id\n1,2,3,0\n1,2,3,0\n1,2.5.1,3,0\n"),
            "row 3: y '2.5.1' is not a number");
}

TEST(ProbePoints, EmptyField) {
  EXPECT_EQ(readError("blank-field.csv", "x,y,z,polygon_id\n1,,3,0\n"), "row 1: y '' is not a number");
}

TEST(ProbePoints, NaN) {
  EXPECT_EQ(readError("nan.csv", "x,y,z,polygon_id\nnan,2,3,0\n"), "row 1: x 'nan' is not finite");
}

TEST(ProbePoints, Infinity) {
  EXPECT_EQ(readError("inf.csv", "x,y,z,polygon_id\n1,2,-inf,0\n"), "row 1: z '-inf' is not finite");
}

TEST(ProbePoints, Overflow) {
  EXPECT_EQ(readError("overflow.csv", "x,y,z,polygon_id\n1e999,2,3,0\n"),
            "row 1: x '1e999' is out of the range of a double");
}

TEST(ProbePoints, PolygonIdNotAnInteger) {
  EXPECT_EQ(readError("id.csv", "x,y,z,polygon_id\n1,2,3,1.0\n"), "row 1: polygon_id '1.0' is not an integer");
}

TEST(ProbePoints, PolygonIdOutOfRange) {
  EXPECT_EQ(validateError({0.5, 0.5, 0}, 2),
            "pts.csv: row 7: polygon_id 2 is out of range (the scene has 2 polygons)");
  EXPECT_EQ(validateError({0.5, 0.5, 0}, -1),
            "pts.csv: row 7: polygon_id -1 is out of range (the scene has 2 polygons)");
}

TEST(ProbePoints, PointOffThePlane) {
  EXPECT_EQ(validateError({0.5, 0.5, 0.001}, 0),
            "pts.csv: row 7: point is 0.001 from the plane of polygon 0 (tolerance 1e-05, 1e-6 of the scene size)");
}

TEST(ProbePoints, PointInTheNotchOfAConcavePolygon) {
  // (1.5, 1.5) is inside the bounding box but outside the L; nearest
  // boundary points are (1, 1.5) and (1.5, 1), 0.5 away.
  EXPECT_EQ(validateError({1.5, 1.5, 0}, 0),
            "pts.csv: row 7: point lies 0.5 outside polygon 0 (tolerance 1e-05, 1e-6 of the scene size)");
}

TEST(ProbePoints, DistanceCombinesPlaneAndRegion) {
  // 3e-6 off the plane and 4e-6 past an edge: 5e-6 in 3D.
  EXPECT_NEAR(distanceToPolygon({5 + 3e-6, 0.5, 1 + 4e-6}, testFrame().polygons[1]), 5e-6, 1e-12);
  EXPECT_EQ(distanceToPolygon({5, 0.25, 0.75}, testFrame().polygons[1]), 0.0);
}

TEST(ProbePoints, PointsOnOrNearTheClosedPolygonAreAccepted) {
  const std::vector<ProbePoint> points = {
      {{0.5, 1.5, 0}, 0, 1},          // inside the L
      {{2, 0.5, 0}, 0, 2},            // on an edge
      {{1, 1, 0}, 0, 3},              // the reflex vertex
      {{2 + 9e-6, 1, 0}, 0, 4},       // just outside a corner, within 1e-5
      {{5 - 9e-6, 0.5, 0.5}, 1, 5},   // just behind the wall's plane
  };
  EXPECT_NO_THROW(validateProbePoints(points, testFrame(), kSize, "pts.csv"));
}

TEST(ProbePoints, WritesSeventeenSignificantDigits) {
  std::ostringstream out;
  writeProbeResults(out, {{{0.1, -2, 1e-20}, 3, 1}, {{1.0 / 3.0, 0, 123456789.125}, 0, 2}}, {100.5, 0.0});
  EXPECT_EQ(out.str(),
            "x,y,z,polygon_id,irradiance\n"
            "0.10000000000000001,-2,9.9999999999999995e-21,3,100.5\n"
            "0.33333333333333331,0,123456789.125,0,0\n");
}

TEST(ProbePoints, WrittenValuesRoundTrip) {
  const double x = 0.7071067811865476, e = 3.0000000000000004;
  std::ostringstream out;
  writeProbeResults(out, {{{x, x, x}, 0, 1}}, {e});
  std::istringstream in(out.str());
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(std::stod(line.substr(0, line.find(','))), x);
  EXPECT_EQ(std::stod(line.substr(line.rfind(',') + 1)), e);
}

TEST(ProbePoints, WriteRefusesMismatchedCounts) {
  std::ostringstream out;
  EXPECT_THROW(writeProbeResults(out, {{{0, 0, 0}, 0, 1}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace penumbra
