#include "geometry/PolygonTriangulation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/Kernel.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

using Point2 = FilteredKernel::Point_2;

bool insideOrOnTriangle(const Point2& a, const Point2& b, const Point2& c, const Point2& q) {
  return CGAL::orientation(a, b, q) != CGAL::RIGHT_TURN &&
         CGAL::orientation(b, c, q) != CGAL::RIGHT_TURN &&
         CGAL::orientation(c, a, q) != CGAL::RIGHT_TURN;
}

}  // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3>& polygon,
                                                   const Vec3& normal) {
  const int axis = dominantAxis(normal);
  const std::vector<Point2> points = dropAxis(polygon, axis);

  std::vector<int> ring(polygon.size());
  std::iota(ring.begin(), ring.end(), 0);
  // Work counter-clockwise in 2D; remember to flip the output back.
  double doubledArea = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    const Point2& q = points[(i + 1) % points.size()];
    doubledArea += p.x() * q.y() - q.x() * p.y();
  }
  const bool flipped = doubledArea < 0.0;
  if (flipped) std::reverse(ring.begin(), ring.end());

  std::vector<std::array<int, 3>> triangles;
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int ia = ring[(i + n - 1) % n], ib = ring[i], ic = ring[(i + 1) % n];
      const Point2 &a = points[ia], &b = points[ib], &c = points[ic];
      const CGAL::Orientation turn = CGAL::orientation(a, b, c);
      if (turn == CGAL::RIGHT_TURN) continue;  // reflex vertex
      if (turn == CGAL::COLLINEAR) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));  // zero-area ear
        clipped = true;
        break;
      }
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        const int iq = ring[j];
        if (iq == ia || iq == ib || iq == ic) continue;
        if (points[iq] == a || points[iq] == b || points[iq] == c) continue;
        if (insideOrOnTriangle(a, b, c, points[iq])) empty = false;
      }
      if (!empty) continue;
      triangles.push_back({ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) break;  // not simple: the loader refuses such polygons
  }
  if (ring.size() == 3 &&
      CGAL::orientation(points[ring[0]], points[ring[1]], points[ring[2]]) != CGAL::COLLINEAR) {
    triangles.push_back({ring[0], ring[1], ring[2]});
  }
  if (flipped)
    for (auto& t : triangles) std::swap(t[0], t[2]);
  return triangles;
}

}  // namespace penumbra
