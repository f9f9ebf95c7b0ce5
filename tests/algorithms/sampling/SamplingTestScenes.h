#pragma once
// Small hand-built scenes for the sampling tests: the frame geometry is made
// here directly (normal, centroid, bounds as the loader makes them), so these
// tests do not depend on scene loading.

#include <string>
#include <vector>

#include "geometry/Vec3.h"
#include "scene/PolygonPlane.h"
#include "scene/Scene.h"

namespace penumbra::testing {

inline ScenePolygon makePolygon(int id, std::vector<Vec3> vertices, int objectIndex = 0) {
  return makeScenePolygon(id, std::move(vertices), objectIndex, id);
}

/// Axis-aligned rectangle at height z, facing +z (up) or -z (down).
inline std::vector<Vec3> rectangleZ(double x0, double y0, double x1, double y1, double z,
                                    bool up) {
  if (up) return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

struct TestScene {
  Scene scene;
  FrameGeometry frame;

  int addPolygon(std::vector<Vec3> vertices, int objectIndex = 0) {
    const int id = static_cast<int>(frame.polygons.size());
    frame.polygons.push_back(makePolygon(id, std::move(vertices), objectIndex));
    return id;
  }
  void finish() {
    Box3 box;
    for (const auto& p : frame.polygons) box.add(p.bounds);
    for (const auto& l : scene.lights)
      for (const auto& v : l.polygon) box.add(v);
    scene.size = box.diagonal();
  }
};

/// A 1 x 0.5 m light facing down at z = 2 over a 4 x 4 m floor (id 0).
inline TestScene lightOverFloor() {
  TestScene t;
  t.scene.name = "light-over-floor";
  t.scene.lights.push_back(
      {"panel", rectangleZ(1.5, 1.75, 2.5, 2.25, 2.0, /*up=*/false), 100.0});
  t.scene.objects.push_back({});
  t.scene.objects.back().name = "floor";
  t.addPolygon(rectangleZ(0.0, 0.0, 4.0, 4.0, 0.0, /*up=*/true));
  t.finish();
  return t;
}

}  // namespace penumbra::testing
