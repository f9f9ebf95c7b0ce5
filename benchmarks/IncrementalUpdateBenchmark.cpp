// The paper's Table 1: per frame, the full computation (mesh and
// backprojections from scratch) against the incremental update from the
// previous frame, measured in the same run on the office scenes with the
// Test 1 and Test 2 motions and on the clutter scenes.
//
// Full: one build per frame (they take tens of seconds); the counter is the
// median over the frames. Incremental: each update k-1 → k is measured
// `repeats` times (stepping back to k-1 in between, untimed) and the median
// kept; the counter is the median over the frames. Speedups are ratios of
// numbers measured in this run.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "meshing/ShadowSolution.h"
#include "BenchmarkScenes.h"

namespace {

using namespace penumbra;

using bench::loadInline;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

template <class F>
double timed(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_FullVersusIncremental(benchmark::State& state, const std::string& sceneFile, bool measureFull) {
  const Scene scene = loadInline(sceneFile);
  const int frames = scene.frameCount();
  const int repeats = 3;
  std::vector<FrameGeometry> geometry;
  for (int k = 0; k < frames; ++k) geometry.push_back(scene.frame(k));
  for (auto _ : state) {
    std::vector<double> full, incremental;
    if (measureFull)
      for (int k = 1; k < frames; ++k) full.push_back(timed([&] { ShadowSolution solution(scene, geometry[k]); }));
    ShadowSolution solution(scene, geometry[0]);
    double facesReevaluated = 0, facesTotal = 0, surfacesTouched = 0, listKiB = 0, voxelKiB = 0;
    for (int k = 1; k < frames; ++k) {
      std::vector<double> runs;
      for (int r = 0; r < repeats; ++r) {
        if (r > 0) solution.update(geometry[k - 1]);
        runs.push_back(timed([&] { solution.update(geometry[k]); }));
        if (!solution.lastUpdate().incremental) state.SkipWithError(solution.lastUpdate().reason.c_str());
      }
      const UpdateReport& u = solution.lastUpdate();
      facesReevaluated += u.facesReevaluated;
      facesTotal += u.facesTotal;
      surfacesTouched += u.dynamicSurfacesRemoved + u.dynamicSurfacesAdded + u.staticSurfacesResswept;
      listKiB = u.intersectionListBytes / 1024.0;
      voxelKiB = u.voxelSurfaceListBytes / 1024.0;
      incremental.push_back(median(runs));
      state.counters["incremental_f" + std::to_string(k) + "_s"] = incremental.back();
      if (measureFull) {
        state.counters["full_f" + std::to_string(k) + "_s"] = full[k - 1];
        state.counters["speedup_f" + std::to_string(k)] = full[k - 1] / incremental.back();
      }
    }
    state.counters["polygons"] = scene.polygonCount();
    state.counters["incremental_median_s"] = median(incremental);
    if (measureFull) {
      state.counters["full_median_s"] = median(full);
      state.counters["speedup_median"] = median(full) / median(incremental);
    }
    state.counters["faces_reevaluated_per_frame"] = facesReevaluated / (frames - 1);
    state.counters["faces_total"] = facesTotal / (frames - 1);
    state.counters["surfaces_touched_per_frame"] = surfacesTouched / (frames - 1);
    state.counters["intersection_lists_KiB"] = listKiB;
    state.counters["voxel_surface_lists_KiB"] = voxelKiB;
  }
}

BENCHMARK_CAPTURE(BM_FullVersusIncremental, office_145_test1, std::string("office-145.scene.json"), true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullVersusIncremental, office_145_test2, std::string("office-145-test2.scene.json"), true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullVersusIncremental, office_307_test1, std::string("office-307.scene.json"), true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullVersusIncremental, office_307_test2, std::string("office-307-test2.scene.json"), true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullVersusIncremental, office_475_test1, std::string("office-475.scene.json"), true)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullVersusIncremental, office_475_test2, std::string("office-475-test2.scene.json"), true)
    ->Unit(benchmark::kSecond)->Iterations(1);
// The clutter scenes: the incremental update alone (a full build is the
// BM_FullMesh figure, minutes long); frame 0 is still built once.
BENCHMARK_CAPTURE(BM_FullVersusIncremental, clutter_2000, std::string("clutter-2000.scene.json"), false)
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullVersusIncremental, clutter_10000, std::string("clutter-10000.scene.json"), false)
    ->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
