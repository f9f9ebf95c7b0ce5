#include "meshing/MotionVolumeBuilder.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace penumbra {

namespace {

using HullKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using HullPoint = HullKernel::Point_3;
using HullMesh = CGAL::Surface_mesh<HullPoint>;

Vec3 toVec(const HullPoint& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

MotionVolume buildMotionVolume(int lightId, const std::vector<Vec3>& lightPolygon, const std::vector<Box3>& boxes,
                               double reach, double margin) {
  std::vector<HullPoint> points;
  for (const Vec3& v : lightPolygon) points.emplace_back(v.x, v.y, v.z);
  for (const Box3& box : boxes) {
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c{(corner & 1) ? box.hi.x + margin : box.lo.x - margin,
                   (corner & 2) ? box.hi.y + margin : box.lo.y - margin,
                   (corner & 4) ? box.hi.z + margin : box.lo.z - margin};
      points.emplace_back(c.x, c.y, c.z);
      if (reach <= 0.0) continue;  // the shaft between the light and the boxes alone
      for (const Vec3& v : lightPolygon) {
        const Vec3 d = c - v;
        const double length = norm(d);
        if (length == 0.0) continue;
        const Vec3 far = v + d * (1.0 + reach / length);
        points.emplace_back(far.x, far.y, far.z);
      }
    }
  }
  std::vector<Vec3> corners;
  for (const HullPoint& p : points) corners.push_back(toVec(p));
  MotionVolume volume = convexHullVolume(corners);
  volume.lightId = lightId;
  return volume;
}

MotionVolume convexHullVolume(const std::vector<Vec3>& given) {
  std::vector<HullPoint> points;
  for (const Vec3& p : given) points.emplace_back(p.x, p.y, p.z);
  MotionVolume volume;
  // Without a solid hull (too few or coplanar points) keep no half-spaces:
  // the volume then holds everything, which is the conservative answer.
  bool solid = false;
  for (std::size_t i = 3; i < points.size() && !solid; ++i)
    solid = !CGAL::coplanar(points[0], points[1], points[2], points[i]) && !CGAL::collinear(points[0], points[1], points[2]);
  if (!solid) {
    for (std::size_t i = 2; i < points.size() && !solid; ++i)
      for (std::size_t j = i + 1; j < points.size() && !solid; ++j)
        solid = !CGAL::collinear(points[0], points[1], points[i]) &&
                !CGAL::coplanar(points[0], points[1], points[i], points[j]);
  }
  if (!solid) return volume;
  HullMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  Vec3 inside{0, 0, 0};
  for (const auto v : hull.vertices()) inside = inside + toVec(hull.point(v));
  inside = inside / static_cast<double>(std::max<std::size_t>(1, hull.number_of_vertices()));
  for (const auto face : hull.faces()) {
    std::vector<Vec3> corners;
    for (const auto v : CGAL::vertices_around_face(hull.halfedge(face), hull)) corners.push_back(toVec(hull.point(v)));
    if (corners.size() != 3) continue;  // convex_hull_3 gives triangles
    Vec3 n = cross(corners[1] - corners[0], corners[2] - corners[0]);
    if (dot(n, inside - corners[0]) > 0) {  // keep every normal pointing out
      std::swap(corners[1], corners[2]);
      n = n * -1.0;
    }
    const double length = norm(n);
    if (length == 0.0) continue;
    const Vec3 unit = n / length;
    volume.planeNormals.push_back(unit);
    double offset = dot(unit, corners[0]);
    for (const Vec3& c : corners) offset = std::fmax(offset, dot(unit, c));
    volume.planeOffsets.push_back(offset);
    volume.boundary.push_back({corners[0], corners[1], corners[2]});
    volume.volume += dot(corners[0], cross(corners[1], corners[2])) / 6.0;
  }
  return volume;
}

bool mayIntersect(const MotionVolume& volume, const Box3& box, double margin) {
  for (std::size_t i = 0; i < volume.planeNormals.size(); ++i) {
    const Vec3& n = volume.planeNormals[i];
    // The box corner furthest inside this half-space.
    const Vec3 c{n.x >= 0 ? box.lo.x : box.hi.x, n.y >= 0 ? box.lo.y : box.hi.y, n.z >= 0 ? box.lo.z : box.hi.z};
    if (dot(n, c) > volume.planeOffsets[i] + margin) return false;
  }
  return true;
}

}  // namespace penumbra
