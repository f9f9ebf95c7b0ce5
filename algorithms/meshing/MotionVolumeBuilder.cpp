#include "meshing/MotionVolumeBuilder.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "geometry/Kernel.h"

namespace penumbra {

namespace {

using HullKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using HullPoint = HullKernel::Point_3;
using HullMesh = CGAL::Surface_mesh<HullPoint>;

Vec3 toVec(const HullPoint& p) { return {p.x(), p.y(), p.z()}; }

/// The normal of the facet (a, b, c), good to rounding in direction. In
/// doubles the cross product of a sliver facet (nearly collinear corners, as
/// a flat set's thickened points give) can point anywhere, and its plane then
/// cuts off part of the hull (an EEE run's hull missed the box blocking it):
/// those are computed exactly.
Vec3 facetNormal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  const Vec3 n = cross(u, v);
  // Each component is off by a few ulps of |u| |v| (the differences round
  // relative to themselves): above 1e-6 of that the direction is good to 1e-9.
  if (norm(n) > 1e-6 * norm(u) * norm(v)) return n;
  const ExactVector3 e = CGAL::cross_product(toExact(b) - toExact(a), toExact(c) - toExact(a));
  return {CGAL::to_double(CGAL::exact(e.x())), CGAL::to_double(CGAL::exact(e.y())), CGAL::to_double(CGAL::exact(e.z()))};
}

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
  MotionVolume volume;
  std::vector<HullPoint> points;
  for (const Vec3& p : given) {
    if (!isFinite(p)) return volume;  // nothing sound to enclose: hold everything
    points.emplace_back(p.x, p.y, p.z);
  }
  if (points.empty()) return volume;
  // Every point is thickened by a hair along the axes, so that the hull is
  // a solid at least that thick: flat or nearly flat sets would otherwise
  // give facets whose planes doubles cannot compute (a wrong plane rejects
  // nothing, but admits far too much).
  double extent = 0.0;
  for (const HullPoint& p : points) extent = std::max(extent, std::sqrt(CGAL::squared_distance(p, points[0])));
  const double hair = 1e-6 * std::max(extent, 1e-9);
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const HullPoint p = points[i];
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {-1.0, 1.0})
        points.emplace_back(p.x() + (axis == 0 ? sign * hair : 0.0), p.y() + (axis == 1 ? sign * hair : 0.0),
                            p.z() + (axis == 2 ? sign * hair : 0.0));
  }
  HullMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  Vec3 inside{0, 0, 0};
  for (const auto v : hull.vertices()) inside = inside + toVec(hull.point(v));
  inside = inside / static_cast<double>(std::max<std::size_t>(1, hull.number_of_vertices()));
  for (const auto face : hull.faces()) {
    std::vector<Vec3> corners;
    for (const auto v : CGAL::vertices_around_face(hull.halfedge(face), hull)) corners.push_back(toVec(hull.point(v)));
    if (corners.size() != 3) continue;  // convex_hull_3 gives triangles
    Vec3 n = facetNormal(corners[0], corners[1], corners[2]);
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

bool hullMayMeetBox(const std::vector<Vec3>& points, const Box3& box, double margin) {
  if (points.empty() || box.empty()) return true;
  double magnitude = std::fmax(maxAbs(box.lo), maxAbs(box.hi));
  double extent = 0.0;
  Vec3 centroid{0, 0, 0};
  for (const Vec3& p : points) {
    if (!isFinite(p)) return true;
    magnitude = std::fmax(magnitude, maxAbs(p));
    extent = std::fmax(extent, norm(p - points.front()));
    centroid = centroid + p;
  }
  centroid = centroid / static_cast<double>(points.size());
  // What convexHullVolume's widened points add along any unit direction
  // (at most √3 hairs), and the rounding of the dot products below.
  const double hair = 1e-6 * std::fmax(extent, 1e-9);
  const double threshold = margin + 2.0 * hair + 64 * std::numeric_limits<double>::epsilon() * magnitude;
  auto farthestCorner = [&](const Vec3& u) {
    return Vec3{u.x >= 0 ? box.hi.x : box.lo.x, u.y >= 0 ? box.hi.y : box.lo.y, u.z >= 0 ? box.hi.z : box.lo.z};
  };
  // x: a point of D = hull − box (a convex set), stepped towards D's point
  // nearest the origin. Along u = x / |x|, D's lowest point s certifies a
  // separation when u · s exceeds the threshold.
  Vec3 x = centroid - (box.lo + box.hi) * 0.5;
  for (int step = 0; step < 64; ++step) {
    const double length = norm(x);
    if (!(length > threshold)) return true;  // a point of the hull that near the box
    const Vec3 u = x / length;
    const Vec3* lowest = &points.front();
    for (const Vec3& p : points)
      if (dot(u, p) < dot(u, *lowest)) lowest = &p;
    const Vec3 s = *lowest - farthestCorner(u);
    if (dot(u, s) > threshold) return false;
    const Vec3 d = s - x;
    const double dd = dot(d, d);
    if (!(dd > 0)) return true;
    const double gamma = std::clamp(-dot(x, d) / dd, 0.0, 1.0);
    if (!(gamma > 0)) break;
    x = x + d * gamma;
  }
  // Undecided (the steps converge slowly where the nearest point lies on a
  // facet): separating axes decide. Two disjoint convex polytopes are
  // separated along a facet normal of one or the cross product of an edge of
  // each; every plane through three of the points and every pair's direction
  // crossed with a box axis contain those, and a separation along any
  // direction is sound (so are extra axes; rounding only loses some).
  if (points.size() > 16) return mayIntersect(convexHullVolume(points), box, margin);
  auto separates = [&](const Vec3& axis) {
    const double length = norm(axis);
    if (!(length > 0)) return false;
    const Vec3 u = axis / length;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const Vec3& p : points) {
      lo = std::fmin(lo, dot(u, p));
      hi = std::fmax(hi, dot(u, p));
    }
    const double far = dot(u, farthestCorner(u)), near = dot(u, farthestCorner(u * -1.0));
    return lo > far + threshold || hi < near - threshold;
  };
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& axis : axes)
    if (separates(axis)) return false;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 d = points[j] - points[i];
      for (const Vec3& axis : axes)
        if (separates(cross(d, axis))) return false;
      for (std::size_t k = j + 1; k < n; ++k)
        if (separates(cross(d, points[k] - points[i]))) return false;
    }
  return true;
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
