// penumbra-batch study on the tiny two-frame scene: the CSV holds every
// method on every frame and point set, its exact rows agree with the
// brute-force reference to 1e-9 of the scene maximum, Monte Carlo's error
// falls as its rays grow, and summary.json answers the trade-off questions.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "BatchTestSupport.h"

namespace penumbra::test {
namespace {

std::vector<std::map<std::string, std::string>> readCsv(const fs::path& path) {
  std::istringstream in(readText(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    for (std::string f; std::getline(h, f, ',');) header.push_back(f);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::map<std::string, std::string> row;
    std::size_t i = 0;
    for (std::string f; i < header.size(); ++i) {
      std::getline(r, f, ',');
      row[header[i]] = f;
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(StudyCommand, MeasuresEveryMethodAndTheExactOnesAgreeWithTheReference) {
  const fs::path dir = workFolder("study");
  const BatchResult r = runBatch({"study", std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes/tiny-box.scene.json",
                                  "--out", "out", "--points", "150", "--tolerances", "0.1",
                                  "--spacings", "0.4", "--rays", "16,1024", "--image-pixels", "24",
                                  "--no-plots"},
                                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("study: "), std::string::npos) << "progress on standard error";
  const auto rows = readCsv(dir / "out" / "study.csv");
  std::set<std::string> methods;
  std::map<std::string, double> monteCarloMean;  // "frame set rays"
  for (const auto& row : rows) {
    methods.insert(row.at("method"));
    EXPECT_EQ(row.at("non_finite"), "0") << row.at("method") << " " << row.at("parameter");
    if (row.at("method") == "exact-incremental" || row.at("method") == "exact-full")
      EXPECT_LE(std::stod(row.at("max_error")), 1e-9) << row.at("method") << " " << row.at("point_set");
    if (row.at("method") == "monte-carlo")
      monteCarloMean[row.at("frame") + " " + row.at("point_set") + " " + row.at("parameter")] =
          std::stod(row.at("mean_error"));
    EXPECT_GT(std::stod(row.at("seconds_per_frame")), 0.0);
  }
  EXPECT_EQ(methods, (std::set<std::string>{"exact-full", "exact-incremental", "monte-carlo", "reference",
                                            "refined", "uniform"}));
  for (const char* frame : {"0", "1"})
    for (const char* set : {"probe", "boundary", "vertices"}) {
      const std::string key = std::string(frame) + " " + set + " ";
      EXPECT_LT(monteCarloMean.at(key + "1024"), 0.5 * monteCarloMean.at(key + "16")) << key;
    }

  const auto summary = nlohmann::json::parse(readText(dir / "out" / "summary.json"));
  EXPECT_GT(summary.at("scene_maximum_irradiance").get<double>(), 0.0);
  bool answered = false;
  for (const auto& t : summary.at("trade_off"))
    if (t.at("point_set") == "vertices" && t.at("statistic") == "p99") {
      answered = true;
      EXPECT_TRUE(t.at("exact_is_incremental").get<bool>());
      EXPECT_GT(t.at("times_longer_than_exact").get<double>(), 0.0);
    }
  EXPECT_TRUE(answered);
  EXPECT_TRUE(fs::exists(dir / "out" / "frame_0001_methods.png"));
}

}  // namespace
}  // namespace penumbra::test
