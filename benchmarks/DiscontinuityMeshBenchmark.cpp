// Full (from scratch) discontinuity mesh and backprojections per frame on the
// paper's office scenes: where the time goes, with counts as counters.

#include <benchmark/benchmark.h>

#include "meshing/ShadowSolution.h"
#include "BenchmarkScenes.h"

namespace {

using namespace penumbra;

using bench::loadInline;

void BM_FullMesh(benchmark::State& state, const std::string& sceneFile) {
  const Scene scene = loadInline(sceneFile);
  const FrameGeometry frame = scene.frame(0);
  for (auto _ : state) {
    const ShadowSolution solution(scene, frame);
    const MesherStats& stats = solution.mesher().stats();
    state.counters["polygons"] = scene.polygonCount();
    state.counters["surfaces"] = static_cast<double>(solution.mesher().surfaces().size());
    state.counters["faces"] = static_cast<double>(solution.faces().size());
    state.counters["cast_s"] = stats.secondsEnumerateAndCast;
    state.counters["insert_s"] = stats.secondsInsert;
    state.counters["backprojection_s"] = solution.secondsBackprojection();
    for (int t = 1; t <= 6; ++t) state.counters["type" + std::to_string(t)] = stats.surfacesByType[t];
  }
}
BENCHMARK_CAPTURE(BM_FullMesh, known_full_block, std::string("known/full-block.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullMesh, office_145, std::string("office-145.scene.json"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullMesh, office_307, std::string("office-307.scene.json"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullMesh, office_475, std::string("office-475.scene.json"))->Unit(benchmark::kSecond)->Iterations(1);
// The two ends of issue 3's growth goal (10,000 polygons under 15x the time of 1,000), same room, two lights.
BENCHMARK_CAPTURE(BM_FullMesh, clutter_1000, std::string("clutter-1000.scene.json"))->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_FullMesh, clutter_10000, std::string("clutter-10000.scene.json"))->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
