// Cost per point of the exact reference path (brute-force clipping of every
// occluder in the shaft) on the default scene: the baseline that the
// discontinuity mesh and its backprojections must beat by a wide margin.

#include <benchmark/benchmark.h>

#include <random>

#include "irradiance/ReferenceIrradiance.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace {

using namespace penumbra;

const Scene& defaultScene() {
  static const Scene scene =
      loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/office-145.scene.json",
                [](const std::string& path, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
                  throw SceneError(path + ": the benchmark scenes are inline");
                })
          .scene;
  return scene;
}

/// Random points on the polygons facing up (floor, desk, shelves): where shadows fall.
std::vector<std::pair<Vec3, int>> upwardPoints(const FrameGeometry& frame, int count) {
  std::vector<int> upward;
  for (const auto& polygon : frame.polygons)
    if (polygon.normal.z > 0.99) upward.push_back(polygon.id);
  std::mt19937 random(11);
  std::vector<std::pair<Vec3, int>> points;
  while (static_cast<int>(points.size()) < count) {
    const auto& polygon = frame.polygons[upward[random() % upward.size()]];
    // A random convex combination of the first triangle fan lies inside convex polygons.
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double a = unit(random), b = unit(random);
    if (a + b > 1) { a = 1 - a; b = 1 - b; }
    const std::size_t k = 1 + random() % (polygon.vertices.size() - 2);
    const Vec3 p = polygon.vertices[0] + (polygon.vertices[k] - polygon.vertices[0]) * a +
                   (polygon.vertices[k + 1] - polygon.vertices[0]) * b;
    points.emplace_back(p, polygon.id);
  }
  return points;
}

void BM_ReferenceProbeDefaultScene(benchmark::State& state) {
  const Scene& scene = defaultScene();
  const FrameGeometry frame = scene.frame(0);
  const ReferenceIrradiance reference(scene, frame);
  const auto points = upwardPoints(frame, 256);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [p, id] = points[i++ % points.size()];
    benchmark::DoNotOptimize(reference.irradiance(p, id));
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(scene.polygonCount()) + " polygons");
}
BENCHMARK(BM_ReferenceProbeDefaultScene)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

