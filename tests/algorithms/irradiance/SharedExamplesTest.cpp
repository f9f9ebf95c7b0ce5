// The independent reference values shipped in shared/examples: the exact
// reference path must agree to 1e-9 of the scene's maximum at every point.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "irradiance/ReferenceIrradiance.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace penumbra {
namespace {

struct ExpectedRow {
  int frame;
  Vec3 p;
  int polygonId;
  double irradiance;
};

std::vector<ExpectedRow> readExpected(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<ExpectedRow> rows;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    ExpectedRow row{};
    fields >> row.frame >> row.p.x >> row.p.y >> row.p.z >> row.polygonId >> row.irradiance;
    rows.push_back(row);
  }
  return rows;
}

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
  const auto rows = readExpected(dir + "clutter-300.expected.csv");
  ASSERT_GT(rows.size(), 200u);
  double maximum = 0.0;
  for (const auto& row : rows) maximum = std::max(maximum, row.irradiance);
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
