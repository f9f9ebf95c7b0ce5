// The exact reference against Embree shadow rays on random points of the
// default scene, shadowed ones included: within 3 standard errors each, and
// no bias over all points together.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "irradiance/Lambert.h"
#include "irradiance/ReferenceIrradiance.h"
#include "sampling/MonteCarloIrradiance.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

/// Random points on upward quads of the objects named (all objects if empty).
std::vector<std::pair<Vec3, int>> randomPointsFacingUp(const Scene& scene, const FrameGeometry& frame,
                                                       const std::string& objectName, int count,
                                                       unsigned seed) {
  std::vector<int> upward;
  for (const auto& polygon : frame.polygons)
    if (polygon.normal.z > 0.99 && polygon.vertices.size() == 4 &&
        (objectName.empty() || scene.objects[polygon.objectIndex].name == objectName))
      upward.push_back(polygon.id);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  std::vector<std::pair<Vec3, int>> points;
  for (int i = 0; i < count; ++i) {
    const int id = upward[random() % upward.size()];
    const auto& v = frame.polygons[id].vertices;
    // Bilinear point of a planar convex quad: inside it.
    const double s = unit(random), t = unit(random);
    points.emplace_back(v[0] * ((1 - s) * (1 - t)) + v[1] * (s * (1 - t)) + v[2] * (s * t) + v[3] * ((1 - s) * t), id);
  }
  return points;
}

TEST(ReferenceVsMonteCarlo, DefaultSceneWithinThreeStandardErrors) {
  const Scene scene =
      loadScene(std::string(PENUMBRA_SOURCE_DATA_DIR) + "/office-145.scene.json",
                [](const std::string& path, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
                  throw SceneError(path + ": unexpected mesh");
                })
          .scene;
  for (int frameIndex : {0, 2}) {
    const FrameGeometry frame = scene.frame(frameIndex);
    const ReferenceIrradiance reference(scene, frame);
    const MonteCarloIrradiance monteCarlo(scene, frame);
    double sumDifference = 0.0, sumVariance = 0.0;
    int partlyShadowed = 0;
    // Everywhere, and on the desk where the floating box casts its penumbra.
    auto points = randomPointsFacingUp(scene, frame, "", 60, 5 + frameIndex);
    const auto onDesk = randomPointsFacingUp(scene, frame, "desk", 40, 9 + frameIndex);
    points.insert(points.end(), onDesk.begin(), onDesk.end());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& [p, id] = points[i];
        const double exact = reference.irradiance(p, id);
      const auto estimate = monteCarlo.estimate(p, id, 4096, 100 + i);
      EXPECT_LE(std::fabs(exact - estimate.mean), 3 * estimate.standardError + 1e-12)
          << "frame " << frameIndex << " point " << p << " polygon " << id << " exact " << exact
          << " mc " << estimate.mean << " ± " << estimate.standardError;
      sumDifference += exact - estimate.mean;
      sumVariance += estimate.standardError * estimate.standardError;
      const double unoccluded =
          scene.lights[0].radiance * unoccludedPolygonFactor(p, frame.polygons[id].normal, scene.lights[0].polygon);
      partlyShadowed += exact > 0.0 && exact < 0.999 * unoccluded;
    }
    EXPECT_LE(std::fabs(sumDifference), 3 * std::sqrt(sumVariance)) << "frame " << frameIndex;
    EXPECT_GT(partlyShadowed, 3) << "the points must include penumbra";
  }
}

}  // namespace
}  // namespace penumbra
