// penumbra-batch run SCENE --out DIR [--frames A:B] [--mode incremental|full]
// [--tolerance T] [--grid N]: the complete discontinuity mesh and exact
// irradiance of each frame (contract §2): frame_KKKK.vtp, frame_KKKK_edges.vtp
// and stats.json, staged and moved into place only when every frame is done.
//
// Frame A is computed from scratch; in incremental mode (the default) every
// later frame comes from the paper's incremental update of the previous
// one (ShadowSolution::update), in full mode from scratch. The work goes
// through the filters' pipeline (filters/module), as in the app. stats.json
// reports per frame the update's steps, counts, motion volumes and memory.

#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "AtomicOutput.h"
#include "BatchPipeline.h"
#include "vtkPenumbraShadowState.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "PenumbraMeshIO.h"
#include "meshing/Refinement.h"
#include "meshing/ShadowSolution.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

namespace {

/// How the corners of this frame's output got their values where the face's
/// own backprojection did not rebuild there (ShadowSolution's counters run
/// over the solution's life: a full frame starts a new one).
struct CornerCounts {
  long long neighbour = 0, nudged = 0, reference = 0;
};
class CornerCounter {
 public:
  CornerCounts thisFrame(const ShadowSolution& solution) {
    const CornerCounts now{solution.neighbourCorners(), solution.nudgedCorners(), solution.referenceFallbacks()};
    const CornerCounts before = &solution == last_ ? total_ : CornerCounts{};
    last_ = &solution;
    total_ = now;
    return {now.neighbour - before.neighbour, now.nudged - before.nudged, now.reference - before.reference};
  }

 private:
  const ShadowSolution* last_ = nullptr;
  CornerCounts total_;
};

std::string frameName(int k, const char* suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%04d%s", k, suffix);
  return name;
}

/// The process's peak resident set so far, in bytes (Linux: ru_maxrss in KiB).
long long peakResidentBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return -1;
  return static_cast<long long>(usage.ru_maxrss) * 1024;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// What the incremental update of one frame did (UpdateReport), for stats.json.
nlohmann::ordered_json updateJson(const UpdateReport& u) {
  nlohmann::ordered_json j;
  j["moved_objects"] = u.movedObjects;
  j["motion_volume_kind"] = u.volumeKind;
  double volume = 0.0;
  for (const MotionVolume& v : u.motionVolumes) volume += v.volume;
  j["motion_volumes"] = u.motionVolumes.size();
  j["motion_volume_m3"] = volume;
  j["modified_regions"] = u.modifiedRegions.size();
  j["dynamic_surfaces_removed"] = u.dynamicSurfacesRemoved;
  j["dynamic_surfaces_added"] = u.dynamicSurfacesAdded;
  j["static_surfaces_considered"] = u.staticSurfacesConsidered;
  j["static_surfaces_reswept"] = u.staticSurfacesResswept;
  j["static_eee_recast"] = u.staticEeeRecast;
  j["static_eee_recast_whole"] = u.staticEeeRecastWhole;
  j["static_surfaces_changed"] = u.staticSurfacesChanged;
  j["dynamic_edges_deleted"] = u.dynamicEdgesDeleted;
  j["static_edges_deleted"] = u.staticEdgesDeleted;
  j["segments_inserted"] = u.segmentsInserted;
  j["receivers_touched"] = u.receiversTouched;
  j["faces_modified"] = u.facesModified;
  j["faces_reevaluated"] = u.facesReevaluated;
  j["faces_total"] = u.facesTotal;
  j["pieces_outside_volume"] = u.piecesOutsideVolume;
  j["horizon_receivers_recomputed"] = u.horizonReceiversRecomputed;
  j["intersection_list_bytes"] = u.intersectionListBytes;
  j["voxel_surface_list_bytes"] = u.voxelSurfaceListBytes;
  j["step_seconds"] = {{"motion_volume", u.secondsMotionVolume},
                       {"find_changed_space_and_ds", u.secondsFindChanged},
                       {"static_visibility", u.secondsStaticVisibility},
                       {"horizon_events_within_static_visibility", u.secondsHorizonEvents},
                       {"eee_recast_within_static_visibility", u.secondsStaticEee},
                       {"process_modified_edges", u.secondsProcessEdges},
                       {"dynamic_surfaces", u.secondsDynamicSurfaces},
                       {"cleanup_and_insert", u.secondsCleanupAndInsert},
                       {"backprojection", u.secondsBackprojection},
                       {"total", u.secondsTotal}};
  return j;
}

std::string joined(const std::vector<int>& list) {
  std::string text;
  for (int v : list) text += (text.empty() ? "" : ",") + std::to_string(v);
  return text;
}

/// The scene analysis of the frame and what the mesher skipped by it (issue 9).
nlohmann::ordered_json analysisJson(const DiscontinuityMesher& mesher, const RunOptions& options) {
  const SceneAnalysis& a = mesher.analysis();
  const MesherStats& m = mesher.stats();
  nlohmann::ordered_json j;
  j["enabled"] = !options.noSceneAnalysis;
  j["boundaries_only"] = options.boundariesOnly;
  j["seed_backprojections"] = options.seedBackprojections;
  j["lights_asked"] = options.lights;
  j["receivers_asked"] = a.receiversAsked();
  j["incremental_structures"] = m.incrementalStructures;
  j["silent_occluders_tested"] = a.silentOccludersTested();
  j["seconds"] = a.seconds();
  nlohmann::ordered_json lights = nlohmann::ordered_json::array();
  for (int l = 0; l < a.lightCount(); ++l) {
    const LightAnalysisCounts& c = a.counts(l);
    lights.push_back({{"light", l},
                      {"asked", a.lightAsked(l)},
                      {"receivers_unseen", c.unseenReceivers},
                      {"receivers_unoccluded", c.unoccludedReceivers},
                      {"receivers_shadowed", c.shadowedReceivers},
                      {"polygons_behind_light", c.polygonsBehindLight},
                      {"polygons_casting", c.castingPolygons},
                      {"polygons_silent", c.silentPolygons}});
  }
  j["per_light"] = std::move(lights);
  const SkipCounts& s = m.skips;
  j["skipped"] = {{"lights_not_asked", s.lightsNotAsked},
                  {"features_of_silent_polygons", s.featuresOfSilentPolygons},
                  {"horizon_searches", s.horizonSearchesSkipped},
                  {"light_plane_traces", s.lightPlaneTracesSkipped},
                  {"contact_receivers", s.contactReceiversSkipped},
                  {"pieces_on_receivers_not_asked", s.piecesOnReceiversNotAsked},
                  {"ev_not_extremal", s.evNotExtremal}};
  j["exact_tests"] = {{"non_emitter_pairs_considered", s.nonEmitterPairsConsidered},
                      {"non_emitter_pairs_with_line", s.nonEmitterPairsWithLine},
                      {"eee_keys_considered", s.eeeKeysConsidered},
                      {"eee_keys_with_line", s.eeeKeysWithLine}};
  j["intersection_list_bytes"] = m.intersectionListBytes;
  j["voxel_surface_list_bytes"] = m.voxelSurfaceListBytes;
  return j;
}

}  // namespace

int runRun(const RunOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(options.out, ec) && !std::filesystem::is_directory(options.out, ec))
    throw InputError(options.out + ": exists and is not a folder");
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance))
    throw InputError("--tolerance must be a number >= 0 (relative to the frame's maximum irradiance)");
  if (options.grid < 1) throw InputError("--grid must be a positive number of voxels per axis");

  const Scene scene = loadSceneReportingWarnings(options.scene);
  const auto [first, last] = parseFrameRange(scene, options.frames);
  if (options.mode != "incremental" && options.mode != "full")
    throw InputError("--mode '" + options.mode + "': expected incremental or full");

  RefinementOptions refinementOptions;
  refinementOptions.tolerance = options.tolerance;

  // Frames are written into the staging folder as they are done; an error
  // drops the folder, so nothing half-written is left.
  AtomicDirectory out(options.out);
  nlohmann::ordered_json stats;
  stats["scene"] = scene.filePath;
  stats["requested_mode"] = options.mode;
  stats["frames"] = nlohmann::ordered_json::array();
  for (int l : options.lights)
    if (l < 0 || l >= static_cast<int>(scene.lights.size()))
      throw InputError("--lights: " + std::to_string(l) + " is not a light index (the scene has " +
                       std::to_string(scene.lights.size()) + ")");
  for (int r : options.receivers)
    if (r < 0 || r >= scene.polygonCount())
      throw InputError("--receivers: " + std::to_string(r) + " is not a PolygonId (the scene has " +
                       std::to_string(scene.polygonCount()) + " polygons)");
  CornerCounter cornerCounter;
  BatchPipeline pipeline(options.scene, options.grid, options.tolerance, joined(options.lights),
                         joined(options.receivers), options.boundariesOnly, !options.noSceneAnalysis,
                         options.seedBackprojections,
                         /*incrementalUpdates=*/options.mode == "incremental" && last > first);
  vtkPenumbraShadowState* state = pipeline.state();
  int progressFrame = first;
  if (options.progress || isatty(STDERR_FILENO)) {
    // A line when the stage changes, then at most one every ten seconds.
    auto lastLine = std::chrono::steady_clock::now();
    std::string lastStage;
    const auto runStart = lastLine;
    pipeline.reportProgress([=, &progressFrame](const std::string& stage, double fraction) mutable {
      const auto now = std::chrono::steady_clock::now();
      if (stage == lastStage && now - lastLine < std::chrono::seconds(10)) return;
      lastStage = stage;
      lastLine = now;
      char line[256];
      std::snprintf(line, sizeof line, "run: frame %d: %s %5.1f %% (%.0f s)\n", progressFrame, stage.c_str(),
                    100.0 * fraction, std::chrono::duration<double>(now - runStart).count());
      std::cerr << line << std::flush;
    });
  }
  for (int k = first; k <= last; ++k) {
    progressFrame = k;
    const auto start = std::chrono::steady_clock::now();
    pipeline.light(k, options.mode == "full");
    const double seconds = secondsSince(start);
    const ShadowSolution& solution = *state->GetSolution();
    const UpdateReport& update = state->GetLastReport();
    const bool wentIncremental = k > first && update.incremental;
    if (options.mode == "incremental" && k > first && !wentIncremental)
      warn("frame " + std::to_string(k) + ": " + update.reason);
    const RefinedLighting& lit = state->Lighting(refinementOptions);  // what the irradiance filter computed
    const CornerCounts corners = cornerCounter.thisFrame(*state->GetSolution());
    const double updateSeconds = update.secondsTotal;
    const FrameGeometry& frame = solution.frame();
    const DiscontinuityMesher& mesher = solution.mesher();
    const MesherStats& m = mesher.stats();
    long long vertices = 0, edges = 0, faces = 0;
    for (const ReceiverMesh& mesh : mesher.meshes()) {
      vertices += static_cast<long long>(mesh.vertexCount());
      edges += static_cast<long long>(mesh.edgeCount());
      faces += static_cast<long long>(mesh.faceCount());
    }
    writePolyDataVTP(out.file(frameName(k, ".vtp")).string(), pipeline.litMesh());
    writePolyDataVTP(out.file(frameName(k, "_edges.vtp")).string(), pipeline.edges());

    nlohmann::ordered_json f;
    f["frame"] = k;
    f["mode"] = wentIncremental ? "incremental" : "full";
    f["seconds"] = seconds;
    f["mesh_and_backprojection_seconds"] = updateSeconds;
    f["lighting_output_seconds"] = seconds - updateSeconds;
    f["polygons_relit"] = state->GetLastLightingRelit(options.tolerance);
    f["faces_relit"] = state->GetLastLightingFacesRelit(options.tolerance);
    f["polygons"] = frame.polygons.size();
    // Surfaces with a visible piece; hidden ones are kept for later motion.
    std::size_t liveSurfaces = 0, hiddenSurfaces = 0;
    for (const DiscontinuitySurface& surface : mesher.surfaces()) {
      if (surface.removed) continue;
      (surface.pieces.empty() ? hiddenSurfaces : liveSurfaces) += 1;
    }
    f["discontinuity_surfaces"] = liveSurfaces;
    f["hidden_surfaces_kept"] = hiddenSurfaces;
    f["mesh_vertices"] = vertices;
    f["mesh_faces"] = faces;
    f["mesh_edges"] = edges;
    f["triangles"] = lit.triangles.size();
    nlohmann::ordered_json byType;
    for (int t = 1; t < static_cast<int>(m.surfacesByType.size()); ++t)
      byType[eventTypeName(static_cast<EventType>(t))] = m.surfacesByType[static_cast<std::size_t>(t)];
    f["surfaces_by_type"] = std::move(byType);
    f["surfaces_cast"] = m.surfacesCast;
    f["casts_short"] = m.castsShort;
    f["casts_widened"] = m.castsWidened;
    f["contact_edges"] = m.contactEdges;
    f["phase_seconds"] = {{"enumerate_and_cast", wentIncremental ? 0.0 : m.secondsEnumerateAndCast},
                          {"insert", wentIncremental ? 0.0 : m.secondsInsert},
                          {"backprojection", wentIncremental ? update.secondsBackprojection
                                                             : solution.secondsBackprojection()},
                          {"refinement", lit.stats.seconds}};
    const BackprojectionCounts& b = solution.backprojectionCounts();
    f["backprojection"] = {{"method", options.seedBackprojections || options.boundariesOnly ? "seed" : "propagate"},
                           {"clipped", b.clipped},
                           {"carried", b.carried},
                           {"edited", b.edited},
                           {"edited_strips", b.editedStrips},
                           {"reclipped", b.reclipped},
                           {"hidden_parts", b.hiddenParts},
                           {"seconds_clipping", b.secondsClipping},
                           {"seconds_carrying", b.secondsCarrying},
                           {"seconds_editing", b.secondsEditing}};
    for (std::size_t r = 1; r < b.editRefused.size(); ++r)
      f["backprojection"]["edits_refused"][refusalName(static_cast<AspectEditRefusal>(r))] = b.editRefused[r];
    const RefinementStats& r = lit.stats;
    f["refinement"] = {{"tolerance", options.tolerance},
                       {"maximum_irradiance", r.maximumIrradiance},
                       {"absolute_tolerance", r.absoluteTolerance},
                       {"rounds", r.rounds},
                       {"steiner_points", r.steinerPoints},
                       {"boundary_splits", r.boundarySplits},
                       {"faces_refined", r.facesRefined},
                       {"faces_at_cap", r.facesAtCap},
                       {"faces_over_tolerance", r.facesOverTolerance},
                       {"evaluations", r.evaluations},
                       {"non_finite_triangles", r.nonFiniteTriangles},
                       {"corners_from_neighbours", corners.neighbour},
                       {"corners_nudged", corners.nudged},
                       {"corners_by_reference", corners.reference}};
    f["non_finite_vertices"] = r.nonFiniteVertices;
    if (wentIncremental) f["update"] = updateJson(update);
    f["scene_analysis"] = analysisJson(mesher, options);  // skip counts: of the last full build
    f["grid_resolution"] = {options.grid, options.grid, options.grid};
    f["tolerance"] = options.tolerance;
    f["peak_rss_bytes"] = peakResidentBytes();
    stats["frames"].push_back(std::move(f));

    if (r.nonFiniteVertices > 0)
      warn("frame " + std::to_string(k) + ": " + std::to_string(r.nonFiniteVertices) +
           " triangle corners have a non-finite irradiance (the backprojection could not be rebuilt there)");
    char line[256];
    std::snprintf(line, sizeof line, "run: frame %d (%s): %.3f s, %zu surfaces, %lld faces, %zu triangles\n", k,
                  wentIncremental ? "incremental" : "full",
                  seconds, liveSurfaces, faces, lit.triangles.size());
    std::cerr << line << std::flush;
  }
  {
    std::ofstream json(out.file("stats.json"), std::ios::binary);
    json << stats.dump(2) << '\n';
    json.close();
    if (!json) throw InputError(options.out + ": writing stats.json failed");
  }
  out.commit();
  return 0;
}

}  // namespace penumbra::batch
