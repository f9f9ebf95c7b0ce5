// penumbra-batch: the command line of the interchange contract
// (shared/scene-format.md §2). Only this file catches: every failure becomes
// one `error: MESSAGE` line on standard error and a non-zero exit status.
//
// Exit status: 0 success; 1 bad input (scene, points, files) or any other
// failure; 2 bad usage or a request this build cannot satisfy.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "BatchCommands.h"
#include "BatchCommon.h"
#include "scene/SceneError.h"

namespace {

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace penumbra::batch;

  CLI::App app{"penumbra-batch: exact irradiance of polygonal scenes lit by Lambertian area lights "
               "(contract: shared/scene-format.md)",
               "penumbra-batch"};
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 1 bad input, 2 bad usage or not available.");

  ProbeOptions probe;
  CLI::App* probeCommand = app.add_subcommand(
      "probe", "Exact irradiance at sensor points (POINTS.csv: x,y,z,polygon_id) of frame K; "
               "writes x,y,z,polygon_id,irradiance");
  probeCommand->add_option("scene", probe.scene, "Scene file (*.scene.json)")->required();
  probeCommand->add_option("--frame", probe.frame, "Frame K, from 0")->required();
  probeCommand->add_option("--points", probe.points, "Points CSV with header x,y,z,polygon_id")
      ->required();
  probeCommand->add_option("--out", probe.out, "Result CSV (default: standard output)");
  probeCommand->add_option("--method", probe.method,
                           "mesh: the frame's discontinuity mesh with backprojections; reference: "
                           "exact clipping at each point (slow)")
      ->check(CLI::IsMember({"mesh", "reference"}))
      ->capture_default_str();

  RunOptions run;
  CLI::App* runCommand = app.add_subcommand(
      "run", "Discontinuity mesh and exact irradiance per frame; writes frame_KKKK.vtp, "
             "frame_KKKK_edges.vtp, stats.json");
  runCommand->add_option("scene", run.scene, "Scene file (*.scene.json)")->required();
  runCommand->add_option("--out", run.out, "Output folder")->required();
  runCommand->add_option("--frames", run.frames, "Frames A:B, inclusive (default: all)");
  runCommand->add_option("--mode", run.mode,
                         "Later frames by the incremental update of the previous frame (paper §4; "
                         "equal to a full recompute) or each from scratch")
      ->check(CLI::IsMember({"incremental", "full"}))
      ->capture_default_str();
  runCommand->add_option("--tolerance", run.tolerance,
                         "Refinement: largest linear-interpolation error, relative to the frame's "
                         "maximum irradiance (0: no refinement)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  runCommand->add_option("--grid", run.grid, "Voxels per axis of the regular grid")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  runCommand->add_option("--lights", run.lights,
                         "Only these lights (indices, comma-separated; default: all): the others cast "
                         "nothing and add nothing to the irradiance")
      ->delimiter(',');
  runCommand->add_option("--receivers", run.receivers,
                         "Only these receivers (PolygonIds, comma-separated; default: all): mesh and "
                         "irradiance on them as in the complete result; the others keep their boundary "
                         "and irradiance 0 (not computed); every polygon still occludes")
      ->delimiter(',');
  runCommand->add_flag("--boundaries-only", run.boundariesOnly,
                       "Quick preview: only the maximal umbra/penumbra boundaries (extremal EV surfaces), "
                       "light-plane traces and contacts; no non-emitter EV, EEE or horizon events, so "
                       "irradiance inside penumbrae is not exact (default: the complete mesh)");
  runCommand->add_flag("--seed-backprojections", run.seedBackprojections,
                       "Give every face its backprojection by the whole reference clipping at its "
                       "interior point instead of propagating across the mesh from one seeded face "
                       "(slower; for comparisons)");
  runCommand->add_flag("--no-scene-analysis", run.noSceneAnalysis,
                       "Cast everything, even what the scene analysis proves empty (same result, "
                       "slower; for comparisons)");
  runCommand->add_flag("--progress", run.progress,
                       "Progress lines on standard error while a frame is computed (on by default "
                       "when standard error is a terminal)");

  SensorGridOptions grid;
  CLI::App* gridCommand = app.add_subcommand(
      "sensor-grid",
      "EN 12464-1 calculation grids with exact irradiance on chosen polygons (default: the floor "
      "and desk tops); writes sensor_grid.csv, sensor_grid_PPPP.png, summary.json");
  gridCommand->add_option("scene", grid.scene, "Scene file (*.scene.json)")->required();
  gridCommand->add_option("--out", grid.out, "Output folder")->required();
  gridCommand->add_option("--frame", grid.frame, "Frame K, from 0")->capture_default_str();
  gridCommand->add_option("--spacing", grid.spacing,
                          "Largest grid cell side in metres (default: EN 12464-1, "
                          "p = 0.2 * 5^log10(d), d the polygon's longer side)")
      ->check(CLI::PositiveNumber);
  gridCommand->add_option("--polygons", grid.polygons, "Polygon ids, comma separated")
      ->delimiter(',');

  StudyOptions study;
  CLI::App* studyCommand = app.add_subcommand(
      "study", "What accuracy costs in time: exact mesh (incremental, full, refined), uniform meshes, "
               "Monte Carlo and the brute-force reference on the same points; writes study.csv, "
               "summary.json, error-vs-time plots and irradiance/error pictures");
  studyCommand->add_option("scene", study.scene, "Scene file (*.scene.json)")->required();
  studyCommand->add_option("--out", study.out, "Output folder")->required();
  studyCommand->add_option("--frames", study.frames, "Frames A:B, inclusive (default: the first and the next)");
  studyCommand->add_option("--points", study.points, "Random probe points per frame")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  studyCommand->add_option("--boundary-points", study.boundaryPoints,
                           "Points near discontinuity edges per frame (default: --points)")
      ->check(CLI::Range(0, 10000000));
  studyCommand->add_option("--vertex-points", study.vertexPoints,
                           "Mesh vertices sampled per frame (default: --points)")
      ->check(CLI::Range(1, 10000000));
  studyCommand->add_option("--tolerances", study.tolerances,
                           "Refinement tolerances, comma separated (default 0.1,0.03,0.01,0.003,0.001)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  studyCommand->add_option("--spacings", study.spacings,
                           "Uniform mesh spacings in metres, comma separated (default 0.4,0.2,0.1)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  studyCommand->add_option("--rays", study.rays,
                           "Monte Carlo rays per point, comma separated (default 16,64,256,1024,4096)")
      ->delimiter(',')
      ->check(CLI::Range(1, 100000000));
  studyCommand->add_option("--grid", study.grid, "Voxels per axis of the regular grid")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  studyCommand->add_flag("--full-first-frame-only", study.fullFirstFrameOnly,
                         "Build from scratch only the first frame (saves time on large scenes)");
  studyCommand->add_flag("--uniform-every-frame", study.uniformEveryFrame,
                         "Uniform meshes at every frame (default: the first and the last; their vertices "
                         "take the slow reference path)");
  studyCommand->add_option("--seed", study.seed, "Seed of the points and rays")->capture_default_str();
  studyCommand->add_option("--image-pixels", study.imagePixels,
                           "Pixels along the longer side of the pictures (0: none)")
      ->check(CLI::Range(0, 2000))
      ->capture_default_str();
  studyCommand->add_option("--image-polygon", study.imagePolygon,
                           "Polygon of the pictures (default: the largest facing up)")
      ->check(CLI::NonNegativeNumber);
  studyCommand->add_flag("!--no-plots", study.plots, "Do not draw the error-vs-time plots (they need X)");

  CheckOptions check;
  CLI::App* checkCommand = app.add_subcommand(
      "check", "The frame's solution against the exact reference: mesh faces holding two aspects at "
               "random points (an event missing between them) and backprojections other than the whole "
               "clipping; writes faces_with_two_aspects.csv, backprojection_differences.csv, summary.json");
  checkCommand->add_option("scene", check.scene, "Scene file (*.scene.json)")->required();
  checkCommand->add_option("--out", check.out, "Output folder")->required();
  checkCommand->add_option("--frame", check.frame, "Frame K, from 0")->capture_default_str();
  checkCommand->add_option("--samples", check.samples, "Random points compared per face")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  checkCommand->add_option("--seed", check.seed, "Seed of the points")->capture_default_str();
  checkCommand->add_option("--receivers", check.receivers, "Only these receivers (PolygonIds, comma-separated)")
      ->delimiter(',');
  checkCommand->add_flag("--progress", check.progress, "Progress lines on standard error");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "error: " << oneLine(e.what()) << " (see 'penumbra-batch --help')\n";
    return kExitUsage;
  }

  try {
    if (*probeCommand) return runProbe(probe);
    if (*runCommand) return runRun(run);
    if (*gridCommand) return runSensorGrid(grid);
    if (*studyCommand) return runStudy(study);
    if (*checkCommand) return runCheck(check);
    std::cerr << "error: no subcommand (see 'penumbra-batch --help')\n";
    return kExitUsage;
  } catch (const penumbra::InputError& e) {
    std::cerr << "error: " << oneLine(e.what()) << '\n';
    return kExitInput;
  } catch (const penumbra::UnsupportedError& e) {
    std::cerr << "error: " << oneLine(e.what()) << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << oneLine(e.what()) << '\n';
    return kExitInput;
  }
}
