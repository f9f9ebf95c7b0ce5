// shared/examples/example-office (desk read from an .obj through VTK): the
// exact reference path reproduces the independent values to 1e-9 of the
// maximum in every frame.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <memory>

#include "ExpectedValues.h"
#include "PenumbraSceneIO.h"
#include "irradiance/ReferenceIrradiance.h"

namespace penumbra {
namespace {

TEST(SharedExamples, ExampleOfficeReferenceMatchesIndependentValues) {
  const std::string dir = std::string(PENUMBRA_SHARED_DIR) + "/examples/";
  if (!std::ifstream(dir + "example-office.scene.json")) GTEST_SKIP() << "shared/examples not present";
  const Scene scene = loadSceneWithVTKMeshes(dir + "example-office.scene.json").scene;
  const auto rows = test::readExpectedValues(dir + "example-office.expected.csv");
  ASSERT_GT(rows.size(), 200u);
  const double maximum = test::maximumValue(rows);
  std::map<int, FrameGeometry> frames;
  std::map<int, std::unique_ptr<ReferenceIrradiance>> references;
  std::map<int, int> rowsPerFrame;
  for (const auto& row : rows) {
    if (!references.count(row.frame)) {
      frames[row.frame] = scene.frame(row.frame);
      references[row.frame] = std::make_unique<ReferenceIrradiance>(scene, frames[row.frame]);
    }
    ++rowsPerFrame[row.frame];
    EXPECT_NEAR(references[row.frame]->irradiance(row.p, row.polygonId), row.irradiance, 1e-9 * maximum)
        << "frame " << row.frame << " polygon " << row.polygonId << " at " << row.p;
  }
  EXPECT_GT(rowsPerFrame.size(), 1u) << "moving frames must be covered too";
}

}  // namespace
}  // namespace penumbra
