// penumbra-batch probe: --method mesh (the default: the frame's discontinuity
// mesh with backprojections) and --method reference agree with each other
// and with the shared examples' independent values to 1e-9 of the maximum.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>

#include "BatchTestSupport.h"
#include "ExpectedValues.h"

namespace penumbra::test {
namespace {

void expectAgree(const std::vector<double>& a, const std::vector<double>& b, double tolerance, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tolerance) << what << ", row " << (i + 1);
}

/// Runs probe with both methods; returns {mesh, reference}.
std::pair<std::vector<double>, std::vector<double>> probeBoth(const std::string& scene, int frame,
                                                              const std::vector<Probe>& points, const fs::path& dir) {
  writePoints(dir / "points.csv", points);
  const std::string k = std::to_string(frame);
  const BatchResult mesh = runBatch({"probe", scene, "--frame", k, "--points", "points.csv", "--out", "mesh.csv"}, dir);
  EXPECT_EQ(mesh.status, 0) << mesh.err;
  const BatchResult reference = runBatch(
      {"probe", scene, "--frame", k, "--points", "points.csv", "--out", "reference.csv", "--method", "reference"}, dir);
  EXPECT_EQ(reference.status, 0) << reference.err;
  return {readIrradiance(dir / "mesh.csv"), readIrradiance(dir / "reference.csv")};
}

TEST(ProbeMethods, MeshEqualsReferenceOnTheTinyScene) {
  const std::string scene = std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes/tiny-box.scene.json";
  std::mt19937 random(7);
  std::uniform_real_distribution<double> floor(0.0, 4.0), near(1.0, 3.0);
  std::vector<Probe> points;
  for (int i = 0; i < 150; ++i) points.push_back({{floor(random), floor(random), 0.0}, 0});
  for (int i = 0; i < 150; ++i) points.push_back({{near(random), near(random), 0.0}, 0});  // penumbra, umbra
  points.push_back({{0.0, 0.0, 0.0}, 0});  // a polygon vertex
  points.push_back({{2.0, 0.0, 0.0}, 0});  // on the outline
  for (int frame = 0; frame < 2; ++frame) {
    const auto [mesh, reference] = probeBoth(scene, frame, points, workFolder("probe-tiny"));
    const double maximum = *std::max_element(reference.begin(), reference.end());
    expectAgree(mesh, reference, 1e-9 * maximum, "mesh vs reference");
  }
}

struct SharedCase {
  const char* example;
  int frame;
  bool byDefault;  ///< the others run with PENUMBRA_SLOW_TESTS=1 (minutes each)
};

class SharedExampleProbe : public ::testing::TestWithParam<SharedCase> {};

TEST_P(SharedExampleProbe, MeshEqualsReferenceEqualsIndependentValues) {
  const SharedCase c = GetParam();
  const char* shared = std::getenv("PENUMBRA_SHARED_DIR");
  const std::string dir = std::string(shared && *shared ? shared : PENUMBRA_SHARED_DIR) + "/examples/";
  const std::string scene = dir + c.example + ".scene.json";
  if (!fs::exists(scene)) GTEST_SKIP() << scene << " not present";
  if (!c.byDefault && !std::getenv("PENUMBRA_SLOW_TESTS")) GTEST_SKIP() << "set PENUMBRA_SLOW_TESTS=1 to run";
  const auto rows = readExpectedValues(dir + c.example + ".expected.csv");
  const double maximum = maximumValue(rows);
  std::vector<Probe> points;
  std::vector<double> expected;
  for (const ExpectedRow& row : rows)
    if (row.frame == c.frame) {
      points.push_back({row.p, row.polygonId});
      expected.push_back(row.irradiance);
    }
  ASSERT_GT(points.size(), 20u);
  const auto [mesh, reference] =
      probeBoth(scene, c.frame, points, workFolder(std::string("probe-") + c.example + "-" + std::to_string(c.frame)));
  expectAgree(mesh, reference, 1e-9 * maximum, "mesh vs reference");
  expectAgree(mesh, expected, 1e-9 * maximum, "mesh vs independent");
}

// Building the mesh of a shared example takes minutes on two cores: one
// frame of each by default, a moving one for the office.
INSTANTIATE_TEST_SUITE_P(Examples, SharedExampleProbe,
                         ::testing::Values(SharedCase{"example-office", 0, false}, SharedCase{"example-office", 1, false},
                                           SharedCase{"example-office", 2, true}, SharedCase{"example-office", 3, false},
                                           SharedCase{"clutter-300", 0, true}, SharedCase{"clutter-300", 1, false},
                                           SharedCase{"clutter-300", 2, false}, SharedCase{"clutter-300", 3, false}),
                         [](const ::testing::TestParamInfo<SharedCase>& info) {
                           std::string name = std::string(info.param.example) + "_frame" + std::to_string(info.param.frame);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace penumbra::test
