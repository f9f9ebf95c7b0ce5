#include "study/UniformMesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/PolygonTriangulation.h"
#include "scene/SceneError.h"

namespace penumbra::study {

UniformMesh buildUniformMesh(const FrameGeometry& frame, double spacing,
                             const std::function<double(const Vec3&, int)>& irradiance,
                             const std::function<bool(double)>& progress) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw std::invalid_argument("buildUniformMesh: the spacing must be a finite number > 0");
  UniformMesh mesh;
  const std::size_t polygonCount = frame.polygons.size();
  for (std::size_t id = 0; id < polygonCount; ++id) {
    if (progress && !progress(static_cast<double>(id) / static_cast<double>(polygonCount)))
      throw OperationCancelled("uniform mesh: cancelled");
    const ScenePolygon& polygon = frame.polygons[id];
    const auto ears = triangulatePolygon(polygon.vertices, polygon.normal);
    int earIndex = 0;
    for (const auto& ear : ears) {
      const Vec3 a = polygon.vertices[static_cast<std::size_t>(ear[0])];
      const Vec3 b = polygon.vertices[static_cast<std::size_t>(ear[1])];
      const Vec3 c = polygon.vertices[static_cast<std::size_t>(ear[2])];
      const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
      const int k = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
      // Vertex (i, j), i + j <= k: a + (b - a) i/k + (c - a) j/k, row by row.
      auto index = [k](int i, int j) { return j * (k + 1) - j * (j - 1) / 2 + i; };
      std::vector<Vec3> points;
      std::vector<double> values;
      for (int j = 0; j <= k; ++j) {
        for (int i = 0; i + j <= k; ++i) {
          // The ear's own corners exactly, so neighbouring ears share them.
          Vec3 p = (i == 0 && j == 0) ? a : (i == k ? b : (j == k ? c : a + (b - a) * (double(i) / k) + (c - a) * (double(j) / k)));
          points.push_back(p);
          values.push_back(irradiance(p, polygon.id));
          ++mesh.vertexEvaluations;
        }
      }
      auto emit = [&](int p0, int p1, int p2) {
        LitTriangle t;
        t.polygonId = polygon.id;
        t.frameFaceId = earIndex;
        t.corners = {points[static_cast<std::size_t>(p0)], points[static_cast<std::size_t>(p1)], points[static_cast<std::size_t>(p2)]};
        t.irradiance = {values[static_cast<std::size_t>(p0)], values[static_cast<std::size_t>(p1)], values[static_cast<std::size_t>(p2)]};
        mesh.triangles.push_back(t);
      };
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i + j < k; ++i) {
          emit(index(i, j), index(i + 1, j), index(i, j + 1));
          if (i + j + 1 < k) emit(index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
        }
      }
      ++earIndex;
    }
  }
  return mesh;
}

}  // namespace penumbra::study
