#include "study/TriangleLocator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace penumbra::study {

namespace {

struct Plane2D {
  Vec3 origin, u, v;
  std::array<double, 2> project(const Vec3& p) const {
    const Vec3 d = p - origin;
    return {dot(d, u), dot(d, v)};
  }
};

Plane2D planeOf(const ScenePolygon& polygon) {
  const Vec3 n = polygon.normal;
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 u = normalized(cross(helper, n));
  return {polygon.centroid, u, cross(n, u)};
}

/// Barycentric coordinates of q in the 2D triangle (a, b, c).
std::array<double, 3> barycentric(const std::array<double, 2>& q, const std::array<std::array<double, 2>, 3>& t) {
  const double d = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
  if (d == 0.0) return {-1.0, -1.0, -1.0};
  const double l1 = ((q[0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (q[1] - t[0][1])) / d;
  const double l2 = ((t[1][0] - t[0][0]) * (q[1] - t[0][1]) - (q[0] - t[0][0]) * (t[1][1] - t[0][1])) / d;
  return {1.0 - l1 - l2, l1, l2};
}

struct PolygonBuckets {
  Plane2D plane;
  double minX = 0, minY = 0, cell = 1;
  int columns = 0, rows = 0;
  std::vector<std::vector<int>> buckets;  // row-major, triangle indices
};

}  // namespace

struct TriangleLocator::Impl {
  std::vector<LitTriangle> triangles;
  std::vector<std::array<std::array<double, 2>, 3>> projected;
  std::vector<PolygonBuckets> polygons;  // indexed by PolygonId
};

TriangleLocator::TriangleLocator(const FrameGeometry& frame, std::vector<LitTriangle> triangles)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.triangles = std::move(triangles);
  m.polygons.resize(frame.polygons.size());
  std::vector<std::vector<int>> byPolygon(frame.polygons.size());
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const int id = m.triangles[i].polygonId;
    if (id >= 0 && id < static_cast<int>(byPolygon.size())) byPolygon[static_cast<std::size_t>(id)].push_back(static_cast<int>(i));
  }
  m.projected.resize(m.triangles.size());
  for (std::size_t id = 0; id < frame.polygons.size(); ++id) {
    PolygonBuckets& b = m.polygons[id];
    b.plane = planeOf(frame.polygons[id]);
    const std::vector<int>& list = byPolygon[id];
    if (list.empty()) continue;
    double minX = std::numeric_limits<double>::infinity(), minY = minX, maxX = -minX, maxY = -minX;
    for (int t : list) {
      for (int c = 0; c < 3; ++c) {
        const auto q = b.plane.project(m.triangles[static_cast<std::size_t>(t)].corners[static_cast<std::size_t>(c)]);
        m.projected[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)] = q;
        minX = std::min(minX, q[0]); maxX = std::max(maxX, q[0]);
        minY = std::min(minY, q[1]); maxY = std::max(maxY, q[1]);
      }
    }
    // About two triangles per bucket.
    const double extent = std::max({maxX - minX, maxY - minY, 1e-12});
    const int side = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(list.size()) / 2.0)), 1, 2048);
    b.cell = extent / side * (1.0 + 1e-9);
    b.minX = minX; b.minY = minY;
    b.columns = std::max(1, static_cast<int>(std::ceil((maxX - minX) / b.cell)) + 1);
    b.rows = std::max(1, static_cast<int>(std::ceil((maxY - minY) / b.cell)) + 1);
    b.buckets.assign(static_cast<std::size_t>(b.columns) * static_cast<std::size_t>(b.rows), {});
    for (int t : list) {
      const auto& tri = m.projected[static_cast<std::size_t>(t)];
      double x0 = tri[0][0], x1 = x0, y0 = tri[0][1], y1 = y0;
      for (const auto& q : tri) { x0 = std::min(x0, q[0]); x1 = std::max(x1, q[0]); y0 = std::min(y0, q[1]); y1 = std::max(y1, q[1]); }
      const int c0 = std::clamp(static_cast<int>((x0 - b.minX) / b.cell), 0, b.columns - 1);
      const int c1 = std::clamp(static_cast<int>((x1 - b.minX) / b.cell), 0, b.columns - 1);
      const int r0 = std::clamp(static_cast<int>((y0 - b.minY) / b.cell), 0, b.rows - 1);
      const int r1 = std::clamp(static_cast<int>((y1 - b.minY) / b.cell), 0, b.rows - 1);
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) b.buckets[static_cast<std::size_t>(r * b.columns + c)].push_back(t);
    }
  }
}

TriangleLocator::~TriangleLocator() = default;
TriangleLocator::TriangleLocator(TriangleLocator&&) noexcept = default;
TriangleLocator& TriangleLocator::operator=(TriangleLocator&&) noexcept = default;

int TriangleLocator::locate(const Vec3& p, int polygonId) const {
  const Impl& m = *impl_;
  if (polygonId < 0 || polygonId >= static_cast<int>(m.polygons.size())) return -1;
  const PolygonBuckets& b = m.polygons[static_cast<std::size_t>(polygonId)];
  if (b.buckets.empty()) return -1;
  const auto q = b.plane.project(p);
  const int c = static_cast<int>(std::floor((q[0] - b.minX) / b.cell));
  const int r = static_cast<int>(std::floor((q[1] - b.minY) / b.cell));
  int best = -1;
  double bestMin = -1e-9;  // how far outside (in barycentric units) is still accepted
  // The point's bucket and its neighbours: a point within rounding outside
  // its triangle may fall in the next bucket.
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const int rr = r + dr, cc = c + dc;
      if (rr < 0 || cc < 0 || rr >= b.rows || cc >= b.columns) continue;
      for (int t : b.buckets[static_cast<std::size_t>(rr * b.columns + cc)]) {
        const auto l = barycentric(q, m.projected[static_cast<std::size_t>(t)]);
        const double least = std::min({l[0], l[1], l[2]});
        if (least > bestMin) {
          bestMin = least;
          best = t;
        }
      }
    }
  }
  return best;
}

double TriangleLocator::interpolate(const Vec3& p, int polygonId) const {
  const int t = locate(p, polygonId);
  if (t < 0) return std::numeric_limits<double>::quiet_NaN();
  const Impl& m = *impl_;
  const PolygonBuckets& b = m.polygons[static_cast<std::size_t>(polygonId)];
  const auto l = barycentric(b.plane.project(p), m.projected[static_cast<std::size_t>(t)]);
  const LitTriangle& tri = m.triangles[static_cast<std::size_t>(t)];
  return l[0] * tri.irradiance[0] + l[1] * tri.irradiance[1] + l[2] * tri.irradiance[2];
}

const std::vector<LitTriangle>& TriangleLocator::triangles() const { return impl_->triangles; }

}  // namespace penumbra::study
