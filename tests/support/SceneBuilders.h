#pragma once
// Small scenes built in code for known-answer tests, and an independent
// quadrature of the unoccluded irradiance from a parallelogram light.

#include <cmath>
#include <vector>

#include "scene/Scene.h"

namespace penumbra::test {

inline std::vector<Vec3> quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d) { return {a, b, c, d}; }

/// Axis-aligned rectangle at height z; facing up (+z) or down.
inline std::vector<Vec3> horizontalRect(double x0, double y0, double x1, double y1, double z, bool up) {
  if (up) return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

/// The six outward faces of an axis-aligned box.
inline std::vector<std::vector<Vec3>> boxFaces(Vec3 lo, Vec3 hi) {
  return {
      horizontalRect(lo.x, lo.y, hi.x, hi.y, hi.z, true),
      horizontalRect(lo.x, lo.y, hi.x, hi.y, lo.z, false),
      {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}},
      {{hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}},
      {{lo.x, hi.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}},
      {{hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}},
  };
}

struct SceneBuilder {
  Scene scene;

  SceneBuilder& light(std::vector<Vec3> polygon, double radiance) {
    scene.lights.push_back({"light" + std::to_string(scene.lights.size()), std::move(polygon), radiance});
    return *this;
  }
  SceneBuilder& object(std::vector<std::vector<Vec3>> polygons) {
    SceneObject o;
    o.name = "object" + std::to_string(scene.objects.size());
    o.polygons = std::move(polygons);
    o.firstPolygonId = scene.polygonCount();
    scene.objects.push_back(std::move(o));
    return *this;
  }
  Scene build() {
    scene.size = scene.computeSize();
    return scene;
  }
};

/// Translates every polygon and light of a static scene.
inline Scene translated(Scene scene, const Vec3& offset) {
  for (Light& l : scene.lights)
    for (Vec3& v : l.polygon) v += offset;
  for (SceneObject& o : scene.objects)
    for (auto& polygon : o.polygons)
      for (Vec3& v : polygon) v += offset;
  scene.size = scene.computeSize();
  return scene;
}

/// Gauss–Legendre nodes and weights on [0, 1].
inline void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    nodes[i] = 0.5 * (1.0 - x);
    weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
}

/// ∫ L cosθx cosθl / r² dA over the parallelogram origin + s·u + t·v, s,t ∈ [0,1],
/// by composite Gauss–Legendre (panels × nodes per axis). Independent of the
/// polygon formula; the integrand must be smooth (no horizon inside).
inline double quadratureIrradiance(const Vec3& x, const Vec3& n, const Vec3& origin, const Vec3& u,
                                   const Vec3& v, double radiance, int panels = 16, int order = 20) {
  std::vector<double> nodes, weights;
  gaussLegendre(order, nodes, weights);
  const Vec3 lightNormal = cross(u, v);
  const double area = norm(lightNormal);
  const Vec3 unitLightNormal = lightNormal / area;
  double sum = 0.0;
  for (int pi = 0; pi < panels; ++pi)
    for (int pj = 0; pj < panels; ++pj)
      for (int i = 0; i < order; ++i)
        for (int j = 0; j < order; ++j) {
          const double s = (pi + nodes[i]) / panels, t = (pj + nodes[j]) / panels;
          const Vec3 d = origin + u * s + v * t - x;
          const double r2 = dot(d, d);
          const double cx = std::fmax(0.0, dot(n, d)) / std::sqrt(r2);
          const double cl = std::fabs(dot(unitLightNormal, d)) / std::sqrt(r2);
          sum += weights[i] * weights[j] * cx * cl / r2;
        }
  return radiance * sum * area / (panels * panels);
}

/// Two lights over a floor with two boxes, one resting on the floor: edges of
/// either light, contacts, overlapping shadows.
inline Scene twoLightsTwoBoxes() {
  SceneBuilder b;
  b.light(horizontalRect(-1.2, -0.3, -0.6, 0.3, 2.0, false), 50.0);
  b.light(horizontalRect(0.5, -0.4, 1.1, 0.2, 2.2, false), 80.0);
  b.object({horizontalRect(-3, -3, 3, 3, 0.0, true)});
  b.object(boxFaces({-0.5, -0.4, 0.0}, {0.1, 0.3, 0.5}));
  b.object(boxFaces({0.0, -0.2, 0.8}, {0.4, 0.5, 1.0}));
  return b.build();
}

/// A 1×1 light at z = 1, a 0.8×0.8 occluder at z = 0.5 (turned about z by
/// `degrees`), a floor at z = 0.
inline Scene squareOverFloor(double degrees = 0.0) {
  SceneBuilder b;
  b.light(horizontalRect(-0.5, -0.5, 0.5, 0.5, 1.0, false), 100.0);
  b.object({horizontalRect(-2, -2, 2, 2, 0.0, true)});
  b.object({horizontalRect(-0.4, -0.4, 0.4, 0.4, 0.5, true)});
  Scene scene = b.build();
  if (degrees != 0.0) {
    scene.objects[1].transform.rotationDegrees = degrees;
    scene.size = scene.computeSize();
  }
  return scene;
}

}  // namespace penumbra::test
