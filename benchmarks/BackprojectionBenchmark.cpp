// Backprojections of every face of one built mesh, in one run: propagated
// across the mesh (meshing/BackprojectionPropagation.h: carried where an
// edge has no event of a light, edited by the event where it has one, the
// default), propagated with the whole clipping across every event (no
// edits), and the whole reference clipping at every face. Per-face cost, and
// how it grows with the scene.

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#include "meshing/BackprojectionPropagation.h"
#include "meshing/DiscontinuityMesher.h"
#include "BenchmarkScenes.h"

namespace {

using namespace penumbra;

/// A scene's frame 0 meshed once, shared by the repetitions.
struct Built {
  Scene scene;
  FrameGeometry frame;
  std::unique_ptr<DiscontinuityMesher> mesher;
  std::unique_ptr<ReferenceIrradiance> reference;
  std::vector<std::vector<MeshFace>> faces;  // per receiver mesh
};

const Built& built(const std::string& sceneFile) {
  static std::map<std::string, std::unique_ptr<Built>> cache;
  auto& entry = cache[sceneFile];
  if (!entry) {
    entry = std::make_unique<Built>();
    entry->scene = bench::loadInline(sceneFile);
    entry->frame = entry->scene.frame(0);
    entry->mesher = std::make_unique<DiscontinuityMesher>(entry->scene, entry->frame);
    entry->mesher->build();
    entry->reference = std::make_unique<ReferenceIrradiance>(entry->scene, entry->frame);
    for (const ReceiverMesh& mesh : entry->mesher->meshes()) entry->faces.push_back(mesh.faces());
  }
  return *entry;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_Backprojections(benchmark::State& state, const std::string& sceneFile) {
  const Built& b = built(sceneFile);
  const BackprojectionPropagation solver(b.scene, b.frame, b.mesher->topology(), *b.reference, b.mesher->surfaces());
  const BackprojectionPropagation clipper(b.scene, b.frame, b.mesher->topology(), *b.reference, b.mesher->surfaces(),
                                          /*editAcrossEvents=*/false);
  const std::vector<bool> allLights(b.scene.lights.size(), true);
  for (auto _ : state) {
    BackprojectionCounts propagated, clipped, seeded;
    std::size_t faces = 0;
    auto propagateAll = [&](const BackprojectionPropagation& with, BackprojectionCounts& counts) {
      const auto start = std::chrono::steady_clock::now();
      faces = 0;
      for (std::size_t m = 0; m < b.faces.size(); ++m) {
        std::vector<int> wanted;
        for (const MeshFace& face : b.faces[m]) wanted.push_back(face.faceId);
        faces += wanted.size();
        benchmark::DoNotOptimize(with.propagate(b.mesher->meshes()[m], b.faces[m], wanted,
                                                [](int) { return nullptr; }, allLights, counts));
      }
      return secondsSince(start);
    };
    const double propagateSeconds = propagateAll(solver, propagated);
    const double clipSeconds = propagateAll(clipper, clipped);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t m = 0; m < b.faces.size(); ++m)
      for (const MeshFace& face : b.faces[m])
        benchmark::DoNotOptimize(solver.seed(b.mesher->meshes()[m], face, allLights, seeded));
    const double seedSeconds = secondsSince(start);
    const double perFace = 1e3 / static_cast<double>(std::max<std::size_t>(1, faces));
    state.counters["polygons"] = b.scene.polygonCount();
    state.counters["faces"] = static_cast<double>(faces);
    state.counters["propagate_ms_per_face"] = propagateSeconds * perFace;
    state.counters["seed_ms_per_face"] = seedSeconds * perFace;
    state.counters["clip_across_events_ms_per_face"] = clipSeconds * perFace;
    state.counters["seed_over_propagate"] = seedSeconds / propagateSeconds;
    state.counters["clip_over_propagate"] = clipSeconds / propagateSeconds;
    state.counters["lights"] = static_cast<double>(b.scene.lights.size());
    state.counters["clipped"] = propagated.clipped;
    state.counters["carried"] = propagated.carried;
    state.counters["edited"] = propagated.edited;
    state.counters["edited_strips"] = propagated.editedStrips;
    for (std::size_t r = 1; r < propagated.editRefused.size(); ++r)
      state.counters[std::string("refused_") + refusalName(static_cast<AspectEditRefusal>(r))] =
          propagated.editRefused[r];
    // Per step of the default, the cost of each way (ms): what grows with the scene.
    auto perStep = [](double seconds, int steps) { return steps > 0 ? 1e3 * seconds / steps : 0.0; };
    state.counters["clip_ms_each"] = perStep(propagated.secondsClipping, propagated.clipped);
    state.counters["carry_ms_each"] = perStep(propagated.secondsCarrying, propagated.carried);
    const int editAttempts = propagated.edited + [&] {
      int refused = 0;
      for (std::size_t r = 1; r < propagated.editRefused.size(); ++r) refused += propagated.editRefused[r];
      return refused;
    }();
    state.counters["edit_attempt_ms_each"] = perStep(propagated.secondsEditing, editAttempts);
    state.counters["reclipped"] = propagated.reclipped;
    state.counters["hidden_parts"] = propagated.hiddenParts;
  }
}
BENCHMARK_CAPTURE(BM_Backprojections, office_145, std::string("office-145.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Backprojections, office_307, std::string("office-307.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Backprojections, office_475, std::string("office-475.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Backprojections, clutter_1000, std::string("clutter-1000.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Backprojections, clutter_2000, std::string("clutter-2000.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Backprojections, clutter_10000, std::string("clutter-10000.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);
// clutter-10000's crowding with 1,500 polygons: cost per face at equal crowding.
BENCHMARK_CAPTURE(BM_Backprojections, clutter_dense_1500, std::string("clutter-dense-1500.scene.json"))
    ->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
