#include "scene/SceneValidation.h"

#include <set>
#include <sstream>

#include "geometry/Kernel.h"
#include "scene/PolygonPlane.h"

namespace penumbra {
namespace {

using Point2 = FilteredKernel::Point_2;
using Segment2 = FilteredKernel::Segment_2;

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

// The polygon in 2D, projected onto its plane first, exactly as
// Scene::frame hands it to the lighting code.
std::vector<Point2> planeImage(const std::vector<Vec3>& polygon, const PolygonPlane& plane) {
  return dropAxis(projectOntoPlane(polygon, plane), dominantAxis(plane.normal));
}

}  // namespace

std::optional<std::string> planarPolygonFault(const std::vector<Vec3>& polygon, double sceneSize) {
  if (polygon.size() < 3)
    return "too few vertices: " + std::to_string(polygon.size()) + " (at least 3 are needed)";
  for (std::size_t i = 0; i < polygon.size(); ++i)
    if (!isFinite(polygon[i]))
      return "non-finite vertex: vertex " + std::to_string(i) + " is NaN or infinite";
  std::set<Vec3> seen;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    if (!seen.insert(polygon[i]).second) {
      std::size_t first = 0;
      while (polygon[first] != polygon[i]) ++first;
      return "repeated vertex: vertices " + std::to_string(first) + " and " + std::to_string(i) +
             " are the same point";
    }
  const PolygonPlane plane = polygonPlane(polygon);
  const double minArea = kDegenerateAreaTolerance * sceneSize * sceneSize;
  if (!(plane.area > minArea))
    return "degenerate: area " + formatNumber(plane.area) + " is at most " +
           formatNumber(minArea) + " (1e-12 of the squared scene size)";
  const PlaneDeviation deviation = planeDeviation(polygon, plane);
  const double tolerance = kPlanarityTolerance * sceneSize;
  if (!(deviation.distance <= tolerance))
    return "not planar: vertex " + std::to_string(deviation.vertex) + " is " +
           formatNumber(deviation.distance) + " from the polygon's plane (tolerance " +
           formatNumber(tolerance) + ", 1e-6 of the scene size)";
  return std::nullopt;
}

std::optional<std::string> scenePolygonFault(const std::vector<Vec3>& polygon, double sceneSize) {
  if (auto fault = planarPolygonFault(polygon, sceneSize)) return fault;
  const std::vector<Point2> p = planeImage(polygon, polygonPlane(polygon));
  const std::size_t n = p.size();
  auto edge = [&](std::size_t i) { return Segment2(p[i], p[(i + 1) % n]); };
  for (std::size_t i = 0; i < n; ++i) {
    // Adjacent edges share a vertex; they overlap when the path turns back.
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % n];
    const Point2& c = p[(i + 2) % n];
    if (CGAL::collinear(a, b, c) && !CGAL::collinear_are_strictly_ordered_along_line(a, b, c))
      return "self-intersecting: edges " + std::to_string(i) + " and " +
             std::to_string((i + 1) % n) + " overlap (the boundary folds back at vertex " +
             std::to_string((i + 1) % n) + ")";
  }
  // Boxes of double coordinates compare exactly, so the prefilter never
  // hides an intersection; it only spares most exact tests.
  std::vector<CGAL::Bbox_2> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = p[i].bbox() + p[(i + 1) % n].bbox();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      if (CGAL::do_overlap(boxes[i], boxes[j]) && CGAL::do_intersect(edge(i), edge(j)))
        return "self-intersecting: edges " + std::to_string(i) + " and " + std::to_string(j) +
               " cross or touch";
    }
  return std::nullopt;
}

std::optional<std::string> lightPolygonFault(const std::vector<Vec3>& polygon, double sceneSize) {
  if (auto fault = planarPolygonFault(polygon, sceneSize)) return fault;
  const PolygonPlane plane = polygonPlane(polygon);
  const std::vector<Point2> p = planeImage(polygon, plane);
  // Seen from the lit side the light is counter-clockwise: in the 2D image
  // that is a left turn when the dropped axis points towards the viewer.
  const CGAL::Orientation expected =
      plane.normal[dominantAxis(plane.normal)] > 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
  const std::size_t n = p.size();
  // Every other vertex strictly on the inner side of every edge: strictly
  // convex and winding once (a pentagram passes the turn test alone).
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    for (std::size_t k = 2; k < n; ++k) {
      const std::size_t j = (i + k) % n;
      const CGAL::Orientation side = CGAL::orientation(p[i], p[next], p[j]);
      if (side == expected) continue;
      if (side == CGAL::COLLINEAR && (k == 2 || k == n - 1)) {
        const std::size_t first = k == 2 ? i : j;
        return "not strictly convex: vertices " + std::to_string(first) + ", " +
               std::to_string((first + 1) % n) + " and " + std::to_string((first + 2) % n) +
               " are collinear";
      }
      return "not convex: vertex " + std::to_string(j) + " lies " +
             (side == CGAL::COLLINEAR ? "on the line of" : "outside") + " edge " +
             std::to_string(i) + " (" + std::to_string(i) + "-" + std::to_string(next) + ")";
    }
  }
  return std::nullopt;
}

}  // namespace penumbra
