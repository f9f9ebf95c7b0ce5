// libFuzzer target: the geometry core (discontinuity mesh, backprojections,
// incremental update) on small scenes made from the input bytes. Two kinds:
//   - a random scene: a light over a floor and up to three boxes or quads
//     whose coordinates sit on a coarse grid (1/16 m), turned by multiples of
//     15 degrees, so that coincidences (shared planes, collinear edges,
//     contacts) are frequent; optionally a second pose (incremental update);
//   - a hard case of data/hard/ with each object moved by a tiny amount
//     (k·10^-e m, e from 6 to 15), so near-coincidences replace exact ones.
// A scene the loader refuses is skipped. For one it accepts: every receiver
// arrangement valid, every value finite and within [0, πL], an incremental
// frame with the same edges, faces and values as a full build; with
// PENUMBRA_FUZZ_REFERENCE=1 also sample points equal to the exact reference
// to 1e-6 of the maximum (off by default: the open hard cases of
// docs/robustness.md, missing events, fail it at once). Any violation aborts.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "MeshComparison.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/ShadowSolution.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

namespace {

using nlohmann::json;
using namespace penumbra;

// Mismatch against the reference path that counts as a finding (relative to
// the frame's maximum): far above rounding, far below any real shadow error.
constexpr double kReferenceTolerance = 1e-6;

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

[[noreturn]] void fail(const std::string& what, const std::string& sceneText) {
  std::fprintf(stderr, "penumbra_fuzz_geometry: %s\nscene: %s\n", what.c_str(), sceneText.c_str());
  std::abort();
}

std::vector<std::string> loadHardScenes() {
  std::vector<std::string> texts;
  const std::filesystem::path dir = std::filesystem::path(PENUMBRA_SOURCE_DATA_DIR) / "hard";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().string().size() > 11 &&
        entry.path().string().compare(entry.path().string().size() - 11, 11, ".scene.json") == 0)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    texts.push_back(s.str());
  }
  return texts;
}

json rect(double x0, double y0, double x1, double y1, double z, bool up) {
  if (up) return json::array({{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}});
  return json::array({{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}});
}

json boxFaces(double ax, double ay, double az, double bx, double by, double bz) {
  return json::array({rect(ax, ay, bx, by, bz, true), rect(ax, ay, bx, by, az, false),
                      {{ax, ay, az}, {bx, ay, az}, {bx, ay, bz}, {ax, ay, bz}},
                      {{bx, by, az}, {ax, by, az}, {ax, by, bz}, {bx, by, bz}},
                      {{ax, by, az}, {ax, ay, az}, {ax, ay, bz}, {ax, by, bz}},
                      {{bx, ay, az}, {bx, by, az}, {bx, by, bz}, {bx, ay, bz}}});
}

double grid(std::uint8_t b, double lo, double hi) {  // lo + k/16 within [lo, hi]
  const int steps = static_cast<int>(std::lround((hi - lo) * 16.0));
  return lo + (b % (steps + 1)) / 16.0;
}

json randomScene(Bytes& in) {
  json objects = json::array();
  objects.push_back({{"name", "floor"}, {"polygons", json::array({rect(-2, -2, 2, 2, 0, true)})}});
  const int count = 1 + in.next() % 3;
  bool dynamicUsed = false;
  for (int i = 0; i < count; ++i) {
    const std::uint8_t kind = in.next();
    json o{{"name", "object" + std::to_string(i)}};
    if (kind % 4 == 3) {  // a quad, possibly tilted
      const double x0 = grid(in.next(), -1, 0.5), y0 = grid(in.next(), -1, 0.5), z0 = grid(in.next(), 0, 0.9);
      const double w = 1.0 / 16 + grid(in.next(), 0, 0.5), h = 1.0 / 16 + grid(in.next(), 0, 0.5);
      const double dz = grid(in.next(), -0.25, 0.25);
      o["polygons"] = json::array({json::array({{x0, y0, z0}, {x0 + w, y0, z0}, {x0 + w, y0 + h, z0 + dz},
                                                {x0, y0 + h, z0 + dz}})});
    } else {
      const double ax = grid(in.next(), -1, 0.75), ay = grid(in.next(), -1, 0.75), az = grid(in.next(), 0, 0.875);
      const double sx = 1.0 / 16 + grid(in.next(), 0, 0.5), sy = 1.0 / 16 + grid(in.next(), 0, 0.5);
      const double sz = 1.0 / 16 + grid(in.next(), 0, 0.25);
      o["polygons"] = boxFaces(ax, ay, az, ax + sx, ay + sy, std::min(az + sz, 0.9375));
    }
    if (kind & 4) o["transform"] = {{"rotate", {{"axis", {0, 0, 1}}, {"degrees", 15.0 * (in.next() % 24)}}}};
    if ((kind & 8) && !dynamicUsed) {
      dynamicUsed = true;
      o["dynamic"] = true;
      o["poses"] = json::array({json::object(), {{"translate", {grid(in.next(), -0.25, 0.25),
                                                                grid(in.next(), -0.25, 0.25),
                                                                grid(in.next(), -0.125, 0.125)}}}});
    }
    objects.push_back(o);
  }
  return {{"format", "penumbra-scene/1"},
          {"lights", json::array({{{"name", "panel"}, {"polygon", rect(-0.5, -0.5, 0.5, 0.5, 1.0, false)},
                                   {"radiance", 100.0}}})},
          {"objects", objects}};
}

json perturbedHardCase(Bytes& in, const std::vector<std::string>& hard) {
  json scene = json::parse(hard[in.next() % hard.size()]);
  for (json& o : scene["objects"]) {
    if (in.empty()) break;
    const std::uint8_t choice = in.next();
    if (choice % 3 == 0) continue;  // leave this one exactly where it is
    const double unit = std::pow(10.0, -6.0 - (in.next() % 10));
    const auto step = [&] { return static_cast<std::int8_t>(in.next()) * unit; };
    json t = o.contains("transform") ? o["transform"] : json::object();
    t["translate"] = {step(), step(), step()};
    if (choice % 3 == 2) t["scale"] = 1.0 + step();
    o["transform"] = t;
  }
  return scene;
}

void checkSolution(const Scene& scene, const ShadowSolution& solution, const std::string& text) {
  const auto& meshes = solution.mesher().meshes();
  for (std::size_t r = 0; r < meshes.size(); ++r)
    if (!meshes[r].isValid()) fail("invalid arrangement on receiver " + std::to_string(r), text);
  double bound = 0.0;
  for (const Light& l : scene.lights) bound += M_PI * l.radiance;
  const std::vector<LitTriangle> triangles = solution.litTriangles();
  double maximum = 0.0;
  for (const LitTriangle& t : triangles)
    for (double e : t.irradiance) {
      if (!std::isfinite(e) || e < -1e-9 * bound || e > bound * (1 + 1e-9))
        fail("irradiance " + std::to_string(e) + " on polygon " + std::to_string(t.polygonId), text);
      maximum = std::max(maximum, e);
    }
  static const bool againstReference = [] {
    const char* flag = std::getenv("PENUMBRA_FUZZ_REFERENCE");
    return flag && std::string(flag) == "1";
  }();
  if (!againstReference) return;
  // Triangle centroids (inside a face: no contact singularity) against the reference.
  const ReferenceIrradiance reference(scene, solution.frame());
  const std::size_t stride = std::max<std::size_t>(1, triangles.size() / 12);
  for (std::size_t i = 0; i < triangles.size(); i += stride) {
    const LitTriangle& t = triangles[i];
    const Vec3 centroid = (t.corners[0] + t.corners[1] + t.corners[2]) / 3.0;
    const double mesh = solution.irradiance(centroid, t.polygonId);
    const double exact = reference.irradiance(centroid, t.polygonId);
    if (std::fabs(mesh - exact) > kReferenceTolerance * std::max(maximum, 1e-300) + 1e-300)
      fail("mesh " + std::to_string(mesh) + " vs reference " + std::to_string(exact) + " on polygon " +
               std::to_string(t.polygonId),
           text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> hard = loadHardScenes();
  if (size < 2) return 0;
  Bytes in(data, size);
  const json sceneJson = (in.next() % 2 == 0 || hard.empty()) ? randomScene(in) : perturbedHardCase(in, hard);
  const std::string text = sceneJson.dump();
  const MeshFileReader noMeshes = [](const std::string& path, std::vector<std::string>&)
      -> std::vector<std::vector<Vec3>> { throw SceneError(path + ": no mesh files here"); };
  Scene scene;
  try {
    scene = parseScene(text, "fuzz.scene.json", noMeshes).scene;
  } catch (const InputError&) {
    return 0;  // refused: the loader fuzzer covers refusals
  }
  ShadowSolution solution(scene, scene.frame(0));
  checkSolution(scene, solution, text);
  if (scene.frameCount() > 1) {
    const UpdateReport& report = solution.update(scene.frame(1));
    (void)report;
    checkSolution(scene, solution, text);
    const std::string difference = robustness::compareWithFull(scene, solution);
    if (!difference.empty()) fail("incremental frame 1 differs from a full build: " + difference, text);
  }
  return 0;
}
