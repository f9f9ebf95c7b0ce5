// The independent reference values shipped in shared/examples: the exact
// reference path must agree to 1e-9 of the scene's maximum at every point.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "ExpectedValues.h"
#include "irradiance/ReferenceIrradiance.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

MeshFileReader noMeshes() {
  return [](const std::string& path, std::vector<std::string>&) -> std::vector<std::vector<Vec3>> {
    throw SceneError(path + ": mesh files are read in the filters layer");
  };
}

TEST(SharedExamples, Clutter300ReferenceMatchesIndependentValues) {
  const std::string dir = std::string(PENUMBRA_SHARED_DIR) + "/examples/";
  std::ifstream probe(dir + "clutter-300.scene.json");
  if (!probe) GTEST_SKIP() << "shared/examples not present";
  const Scene scene = loadScene(dir + "clutter-300.scene.json", noMeshes()).scene;
  const auto rows = test::readExpectedValues(dir + "clutter-300.expected.csv");
  ASSERT_GT(rows.size(), 200u);
  const double maximum = test::maximumValue(rows);
  std::map<int, std::unique_ptr<ReferenceIrradiance>> byFrame;
  std::map<int, FrameGeometry> frames;
  for (const auto& row : rows) {
    if (!byFrame.count(row.frame)) {
      frames[row.frame] = scene.frame(row.frame);
      byFrame[row.frame] = std::make_unique<ReferenceIrradiance>(scene, frames[row.frame]);
    }
    EXPECT_NEAR(byFrame[row.frame]->irradiance(row.p, row.polygonId), row.irradiance, 1e-9 * maximum)
        << "frame " << row.frame << " polygon " << row.polygonId << " at " << row.p;
  }
}

}  // namespace
}  // namespace penumbra
