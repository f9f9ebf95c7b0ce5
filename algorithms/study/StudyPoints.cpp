#include "study/StudyPoints.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "geometry/PolygonTriangulation.h"
#include "study/TriangleLocator.h"

namespace penumbra::study {

namespace {

/// Uniform in [0, 1), the same on every platform (std's distributions are not).
double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

/// Index i with probability weights[i] / total, by the running sums.
std::size_t pickByWeight(const std::vector<double>& cumulative, std::mt19937_64& g) {
  const double r = uniform01(g) * cumulative.back();
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), r);
  return std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()), cumulative.size() - 1);
}

using VertexKey = std::tuple<int, double, double, double>;
VertexKey keyOf(int polygonId, const Vec3& p) { return {polygonId, p.x, p.y, p.z}; }

}  // namespace

std::vector<StudyPoint> randomPointsOnPolygons(const FrameGeometry& frame, int count, std::uint64_t seed) {
  struct Ear { Vec3 a, b, c; int polygonId; };
  std::vector<Ear> ears;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const ScenePolygon& polygon : frame.polygons) {
    for (const auto& e : triangulatePolygon(polygon.vertices, polygon.normal)) {
      Ear ear{polygon.vertices[static_cast<std::size_t>(e[0])], polygon.vertices[static_cast<std::size_t>(e[1])],
              polygon.vertices[static_cast<std::size_t>(e[2])], polygon.id};
      total += 0.5 * norm(cross(ear.b - ear.a, ear.c - ear.a));
      ears.push_back(ear);
      cumulative.push_back(total);
    }
  }
  std::vector<StudyPoint> points;
  if (ears.empty() || !(total > 0.0)) return points;
  std::mt19937_64 g(seed);
  points.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const Ear& ear = ears[pickByWeight(cumulative, g)];
    double s = uniform01(g), t = uniform01(g);
    if (s + t > 1.0) { s = 1.0 - s; t = 1.0 - t; }  // fold the square onto the triangle
    points.push_back({ear.a + (ear.b - ear.a) * s + (ear.c - ear.a) * t, ear.polygonId});
  }
  return points;
}

std::vector<StudyPoint> pointsNearDiscontinuityEdges(const FrameGeometry& frame,
                                                     const std::vector<LitTriangle>& mesh, int count,
                                                     double maxDistance, std::uint64_t seed) {
  // An edge is a discontinuity edge when the triangles on its two sides
  // belong to different faces of the mesh.
  struct Side { int triangle; int face; };
  std::map<std::pair<VertexKey, VertexKey>, std::vector<Side>> edges;
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const LitTriangle& tri = mesh[t];
    for (int c = 0; c < 3; ++c) {
      VertexKey a = keyOf(tri.polygonId, tri.corners[static_cast<std::size_t>(c)]);
      VertexKey b = keyOf(tri.polygonId, tri.corners[static_cast<std::size_t>((c + 1) % 3)]);
      if (b < a) std::swap(a, b);
      edges[{a, b}].push_back({static_cast<int>(t), tri.frameFaceId});
    }
  }
  struct Edge { Vec3 a, b; int polygonId; };
  std::vector<Edge> boundary;
  std::vector<double> cumulative;
  double total = 0.0;
  for (const auto& [key, sides] : edges) {
    if (sides.size() != 2 || sides[0].face == sides[1].face) continue;
    const Vec3 a{std::get<1>(key.first), std::get<2>(key.first), std::get<3>(key.first)};
    const Vec3 b{std::get<1>(key.second), std::get<2>(key.second), std::get<3>(key.second)};
    const double length = norm(b - a);
    if (!(length > 0.0)) continue;
    total += length;
    boundary.push_back({a, b, std::get<0>(key.first)});
    cumulative.push_back(total);
  }
  std::vector<StudyPoint> points;
  if (boundary.empty()) return points;
  const TriangleLocator locator(frame, mesh);
  std::mt19937_64 g(seed);
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const Edge& e = boundary[pickByWeight(cumulative, g)];
      const Vec3 n = frame.polygons[static_cast<std::size_t>(e.polygonId)].normal;
      const Vec3 across = normalized(cross(n, e.b - e.a));
      const double side = uniform01(g) < 0.5 ? -1.0 : 1.0;
      const double distance = maxDistance * (0.05 + 0.95 * (1.0 - uniform01(g)));
      const Vec3 p = e.a + (e.b - e.a) * uniform01(g) + across * (side * distance);
      if (locator.locate(p, e.polygonId) < 0) continue;
      points.push_back({p, e.polygonId});
      break;
    }
  }
  return points;
}

std::vector<StudyPoint> meshVertices(const std::vector<LitTriangle>& mesh) {
  std::map<VertexKey, int> seen;
  std::vector<StudyPoint> points;
  for (const LitTriangle& tri : mesh)
    for (const Vec3& corner : tri.corners)
      if (seen.emplace(keyOf(tri.polygonId, corner), static_cast<int>(points.size())).second)
        points.push_back({corner, tri.polygonId});
  return points;
}

std::vector<StudyPoint> sampleOf(const std::vector<StudyPoint>& points, int count, std::uint64_t seed) {
  if (count < 0 || static_cast<std::size_t>(count) >= points.size()) return points;
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 g(seed);
  // Partial Fisher–Yates: the first `count` entries become the sample.
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
    const std::size_t j = i + static_cast<std::size_t>(uniform01(g) * static_cast<double>(order.size() - i));
    std::swap(order[i], order[std::min(j, order.size() - 1)]);
  }
  std::vector<StudyPoint> sample;
  for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) sample.push_back(points[order[i]]);
  return sample;
}

}  // namespace penumbra::study
