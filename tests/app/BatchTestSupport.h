#pragma once
// Running penumbra-batch from a gtest and reading what it wrote.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/Vec3.h"

namespace penumbra::test {

namespace fs = std::filesystem;

struct BatchResult {
  int status = -1;  ///< exit status, -1 when the program did not exit normally
  std::string out, err;
};

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The folders workFolder made in this process; removed at exit when every
/// test passed, kept for a look otherwise.
class WorkFolders : public ::testing::Environment {
 public:
  static std::vector<fs::path>& made() {
    static std::vector<fs::path> folders;
    return folders;
  }
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ec;
    for (const fs::path& dir : made()) fs::remove_all(dir, ec);
  }
};

/// A fresh folder under the test's build folder, one per process (ctest
/// runs the tests of one binary in parallel processes).
inline fs::path workFolder(const std::string& name) {
  static const bool registered = [] {
    ::testing::AddGlobalTestEnvironment(new WorkFolders);
    return true;
  }();
  (void)registered;
  const fs::path dir = fs::path(PENUMBRA_TEST_WORK_DIR) / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  WorkFolders::made().push_back(dir);
  return dir;
}

/// Runs penumbra-batch with `args` in `dir`, capturing both streams.
inline BatchResult runBatch(const std::vector<std::string>& args, const fs::path& dir) {
  std::string command = "cd " + quoted(dir.string()) + " && " + quoted(PENUMBRA_BATCH_EXECUTABLE);
  for (const std::string& a : args) command += " " + quoted(a);
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  command += " > " + quoted(out.string()) + " 2> " + quoted(err.string());
  const int raw = std::system(command.c_str());
  BatchResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readText(out);
  r.err = readText(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

/// Probe points (the contract's POINTS.csv), coordinates round-tripping.
struct Probe {
  Vec3 p;
  int polygonId = 0;
};

inline void writePoints(const fs::path& path, const std::vector<Probe>& points) {
  std::ofstream out(path);
  out << "x,y,z,polygon_id\n";
  char line[160];
  for (const Probe& q : points) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%d\n", q.p.x, q.p.y, q.p.z, q.polygonId);
    out << line;
  }
}

/// The irradiance column of a probe result CSV.
inline std::vector<double> readIrradiance(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<double> values;
  while (std::getline(in, line)) values.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  return values;
}

}  // namespace penumbra::test
