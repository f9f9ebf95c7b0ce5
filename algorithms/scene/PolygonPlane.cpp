#include "scene/PolygonPlane.h"

#include <cfloat>
#include <cmath>

namespace penumbra {

PolygonPlane polygonPlane(const std::vector<Vec3>& polygon) {
  PolygonPlane plane;
  if (polygon.empty()) return plane;
  Vec3 sum;
  for (const Vec3& v : polygon) sum += v;
  plane.centroid = sum / static_cast<double>(polygon.size());
  // Newell's sum about the centroid: the same vector, less cancellation for
  // polygons far from the origin.
  Vec3 newell;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    newell += cross(polygon[i] - plane.centroid, polygon[(i + 1) % n] - plane.centroid);
  const double length = norm(newell);
  plane.area = 0.5 * length;
  if (length > 0 && std::isfinite(length)) plane.normal = newell / length;
  return plane;
}

PlaneDeviation planeDeviation(const std::vector<Vec3>& polygon, const PolygonPlane& plane) {
  PlaneDeviation worst;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const double d = std::fabs(signedPlaneDistance(polygon[i], plane));
    if (worst.vertex < 0 || d > worst.distance) worst = {d, static_cast<int>(i)};
  }
  return worst;
}

std::vector<Vec3> projectOntoPlane(const std::vector<Vec3>& polygon, const PolygonPlane& plane) {
  if (polygon.size() <= 3 || plane.normal == Vec3()) return polygon;  // triangles are planar
  double magnitude = 0;
  for (const Vec3& v : polygon)
    magnitude = std::fmax(magnitude, std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))));
  if (planeDeviation(polygon, plane).distance <= 8 * DBL_EPSILON * magnitude) return polygon;
  std::vector<Vec3> projected;
  projected.reserve(polygon.size());
  for (const Vec3& v : polygon) projected.push_back(v - plane.normal * signedPlaneDistance(v, plane));
  return projected;
}

int dominantAxis(const Vec3& normal) {
  const double ax = std::fabs(normal.x), ay = std::fabs(normal.y), az = std::fabs(normal.z);
  if (az >= ax && az >= ay) return 2;
  return ax >= ay ? 0 : 1;
}

FilteredKernel::Point_2 dropAxis(const Vec3& p, int axis) {
  return {p[(axis + 1) % 3], p[(axis + 2) % 3]};
}

std::vector<FilteredKernel::Point_2> dropAxis(const std::vector<Vec3>& polygon, int axis) {
  std::vector<FilteredKernel::Point_2> points;
  points.reserve(polygon.size());
  for (const Vec3& v : polygon) points.push_back(dropAxis(v, axis));
  return points;
}

ScenePolygon makeScenePolygon(int id, std::vector<Vec3> vertices, int objectIndex, int indexInObject) {
  ScenePolygon polygon;
  polygon.id = id;
  polygon.objectIndex = objectIndex;
  polygon.indexInObject = indexInObject;
  const PolygonPlane plane = polygonPlane(vertices);
  polygon.normal = plane.normal;
  polygon.centroid = plane.centroid;
  for (const Vec3& v : vertices) polygon.bounds.add(v);
  polygon.vertices = std::move(vertices);
  return polygon;
}

}  // namespace penumbra
