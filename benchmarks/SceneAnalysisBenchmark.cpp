// What each skip of the scene analysis and each option asking for less saves
// (issue 9), on the default scene and the 475-polygon office, in one run:
// a full build of frame 0 (mesh and backprojections) per configuration, with
// times and counts as counters.
//
//   build/benchmarks/penumbra_benchmarks --benchmark_filter=BM_SceneAnalysis
//
// Configurations (each against "analysis_off", the same frame casting everything):
//   analysis_off / analysis_on   the file as it is (its floating box is dynamic:
//                                incremental structures kept, so every polygon casts)
//   static_off / static_on       frame 0 with the box held still (a one-frame job):
//                                silent occluders skipped, no incremental structures
//   floor_and_desk               static, receivers = the floor and the desk top
//   boundaries_only              static, the umbra/penumbra preview

#include <benchmark/benchmark.h>

#include "BenchmarkScenes.h"
#include "meshing/ShadowSolution.h"
#include "sampling/SensorGrid.h"

namespace {

using namespace penumbra;

using bench::loadInline;

enum class Config { AnalysisOff, AnalysisOn, StaticOff, StaticOn, FloorAndDesk, BoundariesOnly };

void BM_SceneAnalysis(benchmark::State& state, const std::string& sceneFile, Config config) {
  const Scene fromFile = loadInline(sceneFile);
  const bool still = config != Config::AnalysisOff && config != Config::AnalysisOn;
  const Scene scene = still ? fromFile.heldAt(0) : fromFile;
  const FrameGeometry frame = scene.frame(0);
  MesherOptions options;
  options.sceneAnalysis = config != Config::AnalysisOff && config != Config::StaticOff;
  if (config == Config::FloorAndDesk) options.receivers = defaultSensorPolygons(scene, frame);
  options.boundariesOnly = config == Config::BoundariesOnly;
  for (auto _ : state) {
    const ShadowSolution solution(scene, frame, options);
    const DiscontinuityMesher& mesher = solution.mesher();
    const MesherStats& m = mesher.stats();
    const SceneAnalysis& a = mesher.analysis();
    long long edges = 0;
    for (const ReceiverMesh& mesh : mesher.meshes()) edges += static_cast<long long>(mesh.edgeCount());
    state.counters["polygons"] = scene.polygonCount();
    state.counters["receivers_asked"] = a.receiversAsked();
    state.counters["surfaces_cast"] = m.surfacesCast;
    state.counters["faces"] = static_cast<double>(solution.faces().size());
    state.counters["edges"] = static_cast<double>(edges);
    state.counters["analysis_s"] = m.secondsAnalysis;
    state.counters["cast_s"] = m.secondsEnumerateAndCast;
    state.counters["insert_s"] = m.secondsInsert;
    state.counters["backprojection_s"] = solution.secondsBackprojection();
    state.counters["unseen"] = a.counts(0).unseenReceivers;
    state.counters["unoccluded"] = a.counts(0).unoccludedReceivers;
    state.counters["shadowed"] = a.counts(0).shadowedReceivers;
    state.counters["silent_polygons"] = a.counts(0).silentPolygons;
    state.counters["skip_silent_features"] = m.skips.featuresOfSilentPolygons;
    state.counters["skip_horizon"] = m.skips.horizonSearchesSkipped;
    state.counters["skip_traces"] = m.skips.lightPlaneTracesSkipped;
    state.counters["skip_contacts"] = m.skips.contactReceiversSkipped;
    state.counters["pieces_dropped"] = m.skips.piecesOnReceiversNotAsked;
    state.counters["ev_not_extremal"] = m.skips.evNotExtremal;
    state.counters["nonemitter_pairs"] = m.skips.nonEmitterPairsConsidered;
    state.counters["nonemitter_with_line"] = m.skips.nonEmitterPairsWithLine;
    state.counters["eee_keys"] = m.skips.eeeKeysConsidered;
    state.counters["eee_with_line"] = m.skips.eeeKeysWithLine;
    state.counters["intersection_KiB"] = static_cast<double>(m.intersectionListBytes) / 1024.0;
    state.counters["voxel_lists_KiB"] = static_cast<double>(m.voxelSurfaceListBytes) / 1024.0;
  }
}

#define PENUMBRA_SCENE_ANALYSIS(scene, file)                                                                       \
  BENCHMARK_CAPTURE(BM_SceneAnalysis, scene##_analysis_off, std::string(file), Config::AnalysisOff)                \
      ->Unit(benchmark::kSecond)->Iterations(1);                                                                     \
  BENCHMARK_CAPTURE(BM_SceneAnalysis, scene##_analysis_on, std::string(file), Config::AnalysisOn)                  \
      ->Unit(benchmark::kSecond)->Iterations(1);                                                                     \
  BENCHMARK_CAPTURE(BM_SceneAnalysis, scene##_static_off, std::string(file), Config::StaticOff)                    \
      ->Unit(benchmark::kSecond)->Iterations(1);                                                                     \
  BENCHMARK_CAPTURE(BM_SceneAnalysis, scene##_static_on, std::string(file), Config::StaticOn)                      \
      ->Unit(benchmark::kSecond)->Iterations(1);                                                                     \
  BENCHMARK_CAPTURE(BM_SceneAnalysis, scene##_floor_and_desk, std::string(file), Config::FloorAndDesk)             \
      ->Unit(benchmark::kSecond)->Iterations(1);                                                                     \
  BENCHMARK_CAPTURE(BM_SceneAnalysis, scene##_boundaries_only, std::string(file), Config::BoundariesOnly)          \
      ->Unit(benchmark::kSecond)->Iterations(1)

PENUMBRA_SCENE_ANALYSIS(office_145, "office-145.scene.json");
PENUMBRA_SCENE_ANALYSIS(office_475, "office-475.scene.json");

}  // namespace
