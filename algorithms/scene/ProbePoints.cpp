#include "scene/ProbePoints.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <CGAL/Polygon_2_algorithms.h>

#include "geometry/Kernel.h"
#include "scene/PolygonPlane.h"
#include "scene/SceneError.h"
#include "scene/SceneValidation.h"

namespace penumbra {
namespace {

constexpr const char* kHeader = "x,y,z,polygon_id";

std::string trim(const std::string& text) {
  const char* space = " \t\r";
  const std::size_t first = text.find_first_not_of(space);
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(space) - first + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

[[noreturn]] void fail(const std::string& path, int row, const std::string& reason) {
  throw PointsError(path + ": " + (row > 0 ? "row " + std::to_string(row) + ": " : "") + reason);
}

// from_chars, not strtod: the decimal point must not follow the C locale.
double parseCoordinate(const std::string& field, const char* name, const std::string& path, int row) {
  const char* first = field.data();
  const char* last = first + field.size();
  if (first != last && *first == '+') ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (field.empty() || error == std::errc::invalid_argument || end != last)
    fail(path, row, std::string(name) + " '" + field + "' is not a number");
  if (error == std::errc::result_out_of_range)
    fail(path, row, std::string(name) + " '" + field + "' is out of the range of a double");
  if (!std::isfinite(value)) fail(path, row, std::string(name) + " '" + field + "' is not finite");
  return value;
}

int parsePolygonId(const std::string& field, const std::string& path, int row) {
  const char* first = field.data();
  const char* last = first + field.size();
  if (first != last && *first == '+') ++first;
  long long value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (field.empty() || error == std::errc::invalid_argument || end != last)
    fail(path, row, "polygon_id '" + field + "' is not an integer");
  if (error == std::errc::result_out_of_range || value < INT_MIN || value > INT_MAX)
    fail(path, row, "polygon_id '" + field + "' is out of range");
  return static_cast<int>(value);
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = dot(ab, ab);
  const double t = length2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(p - a, ab) / length2)) : 0.0;
  return norm(p - (a + ab * t));
}

}  // namespace

std::vector<ProbePoint> readProbePoints(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) fail(path, 0, "points file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot open the points file");
  std::string line;
  if (!std::getline(in, line)) fail(path, 0, std::string("empty file (expected the header '") + kHeader + "')");
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a spreadsheet's UTF-8 mark
  std::string header;
  for (const std::string& field : splitFields(line)) header += (header.empty() ? "" : ",") + field;
  if (header != kHeader) fail(path, 0, "bad header '" + trim(line) + "' (expected '" + kHeader + "')");

  std::vector<ProbePoint> points;
  int row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = splitFields(line);
    if (fields.size() != 4)
      fail(path, row, "expected 4 columns (x,y,z,polygon_id), found " + std::to_string(fields.size()));
    ProbePoint point;
    point.position = {parseCoordinate(fields[0], "x", path, row), parseCoordinate(fields[1], "y", path, row),
                      parseCoordinate(fields[2], "z", path, row)};
    point.polygonId = parsePolygonId(fields[3], path, row);
    point.row = row;
    points.push_back(point);
  }
  if (points.empty()) fail(path, 0, "no points after the header");
  return points;
}

double distanceToPolygon(const Vec3& p, const ScenePolygon& polygon) {
  const double offPlane = dot(p - polygon.centroid, polygon.normal);
  const Vec3 inPlane = p - polygon.normal * offPlane;
  const int axis = dominantAxis(polygon.normal);
  const std::vector<FilteredKernel::Point_2> image = dropAxis(polygon.vertices, axis);
  double outside = 0;
  if (CGAL::bounded_side_2(image.begin(), image.end(), dropAxis(inPlane, axis), FilteredKernel()) ==
      CGAL::ON_UNBOUNDED_SIDE) {
    outside = HUGE_VAL;
    const std::size_t n = polygon.vertices.size();
    for (std::size_t i = 0; i < n; ++i)
      outside = std::fmin(outside, distanceToSegment(inPlane, polygon.vertices[i], polygon.vertices[(i + 1) % n]));
  }
  return std::hypot(offPlane, outside);
}

void validateProbePoints(const std::vector<ProbePoint>& points, const FrameGeometry& frame,
                         double sceneSize, const std::string& path) {
  const double tolerance = kPlanarityTolerance * sceneSize;
  const std::string limit = " (tolerance " + formatNumber(tolerance) + ", 1e-6 of the scene size)";
  for (const ProbePoint& point : points) {
    if (point.polygonId < 0 || point.polygonId >= static_cast<int>(frame.polygons.size()))
      fail(path, point.row, "polygon_id " + std::to_string(point.polygonId) + " is out of range (the scene has " +
                                std::to_string(frame.polygons.size()) + " polygons)");
    const ScenePolygon& polygon = frame.polygons[static_cast<std::size_t>(point.polygonId)];
    const double offPlane = std::fabs(dot(point.position - polygon.centroid, polygon.normal));
    if (!(offPlane <= tolerance))
      fail(path, point.row, "point is " + formatNumber(offPlane) + " from the plane of polygon " +
                                std::to_string(point.polygonId) + limit);
    const double distance = distanceToPolygon(point.position, polygon);
    if (!(distance <= tolerance))
      fail(path, point.row, "point lies " + formatNumber(distance) + " outside polygon " +
                                std::to_string(point.polygonId) + limit);
  }
}

void writeProbeResults(std::ostream& out, const std::vector<ProbePoint>& points,
                       const std::vector<double>& irradiance) {
  if (points.size() != irradiance.size())
    throw std::invalid_argument("writeProbeResults: " + std::to_string(points.size()) + " points but " +
                                std::to_string(irradiance.size()) + " irradiance values");
  auto number = [](double value) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 17);
    return std::string(buffer, result.ptr);
  };
  std::string text = "x,y,z,polygon_id,irradiance\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i].position;
    text += number(p.x) + ',' + number(p.y) + ',' + number(p.z) + ',' + std::to_string(points[i].polygonId) +
            ',' + number(irradiance[i]) + '\n';
  }
  out << text;
}

}  // namespace penumbra
