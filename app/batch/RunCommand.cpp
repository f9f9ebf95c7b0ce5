// penumbra-batch run SCENE --out DIR [--frames A:B] [--mode incremental|full]
// [--tolerance T] [--grid N]: the complete discontinuity mesh and exact
// irradiance of each frame (contract §2): frame_KKKK.vtp, frame_KKKK_edges.vtp
// and stats.json, staged and moved into place only when every frame is done.
//
// The incremental update is not written yet: every frame is computed from
// scratch, and stats.json says so ("mode": "full") whatever was asked.

#include <sys/resource.h>

#include <charconv>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "AtomicOutput.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "PenumbraMeshIO.h"
#include "meshing/Refinement.h"
#include "meshing/ShadowSolution.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

namespace {

int parseFrameNumber(const std::string& text, const std::string& whole) {
  int value = -1;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || error != std::errc() || end != last || value < 0)
    throw InputError("--frames '" + whole + "': expected A:B with frame numbers A <= B");
  return value;
}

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

}  // namespace

int runRun(const RunOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(options.out, ec) && !std::filesystem::is_directory(options.out, ec))
    throw InputError(options.out + ": exists and is not a folder");
  if (!(options.tolerance >= 0.0) || !std::isfinite(options.tolerance))
    throw InputError("--tolerance must be a number >= 0 (relative to the frame's maximum irradiance)");
  if (options.grid < 1) throw InputError("--grid must be a positive number of voxels per axis");

  const Scene scene = loadSceneReportingWarnings(options.scene);
  int first = 0, last = scene.frameCount() - 1;
  if (!options.frames.empty()) {
    const auto colon = options.frames.find(':');
    if (colon == std::string::npos)
      throw InputError("--frames '" + options.frames + "': expected A:B with frame numbers A <= B");
    first = parseFrameNumber(options.frames.substr(0, colon), options.frames);
    last = parseFrameNumber(options.frames.substr(colon + 1), options.frames);
    if (first > last)
      throw InputError("--frames '" + options.frames + "': expected A:B with frame numbers A <= B");
    checkFrame(scene, first);
    checkFrame(scene, last);
  }
  if (options.mode == "incremental")
    warn("incremental update not available yet; frames computed from scratch");

  const MesherOptions mesherOptions{{options.grid, options.grid, options.grid}};
  RefinementOptions refinementOptions;
  refinementOptions.tolerance = options.tolerance;

  // Frames are written into the staging folder as they are done; an error
  // drops the folder, so nothing half-written is left.
  AtomicDirectory out(options.out);
  nlohmann::ordered_json stats;
  stats["scene"] = scene.filePath;
  stats["requested_mode"] = options.mode;
  stats["frames"] = nlohmann::ordered_json::array();
  for (int k = first; k <= last; ++k) {
    const FrameGeometry frame = scene.frame(k);  // outlives the solution, which refers to it
    const auto start = std::chrono::steady_clock::now();
    const ShadowSolution solution(scene, frame, mesherOptions);
    const RefinedLighting lit = refineLighting(solution, refinementOptions);
    const double seconds = secondsSince(start);

    const DiscontinuityMesher& mesher = solution.mesher();
    const MesherStats& m = mesher.stats();
    long long vertices = 0, edges = 0, faces = 0;
    for (const ReceiverMesh& mesh : mesher.meshes()) {
      vertices += static_cast<long long>(mesh.vertexCount());
      edges += static_cast<long long>(mesh.edgeCount());
      faces += static_cast<long long>(mesh.faceCount());
    }
    const std::vector<MeshEdgeRecord> edgeRecords = meshEdgeRecords(mesher.meshes());
    writeLitMeshVTP(out.file(frameName(k, ".vtp")).string(), lit.triangles);
    writeMeshEdgesVTP(out.file(frameName(k, "_edges.vtp")).string(), edgeRecords);

    nlohmann::ordered_json f;
    f["frame"] = k;
    f["mode"] = "full";
    f["seconds"] = seconds;
    f["polygons"] = frame.polygons.size();
    f["discontinuity_surfaces"] = mesher.surfaces().size();
    f["mesh_vertices"] = vertices;
    f["mesh_faces"] = faces;
    f["mesh_edges"] = edges;
    f["triangles"] = lit.triangles.size();
    nlohmann::ordered_json byType;
    for (int t = 1; t < static_cast<int>(m.surfacesByType.size()); ++t)
      byType[eventTypeName(static_cast<EventType>(t))] = m.surfacesByType[static_cast<std::size_t>(t)];
    f["surfaces_by_type"] = std::move(byType);
    f["surfaces_cast"] = m.surfacesCast;
    f["contact_edges"] = m.contactEdges;
    f["phase_seconds"] = {{"enumerate_and_cast", m.secondsEnumerateAndCast},
                          {"insert", m.secondsInsert},
                          {"backprojection", solution.secondsBackprojection()},
                          {"refinement", lit.stats.seconds}};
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
                       {"non_finite_triangles", r.nonFiniteTriangles}};
    f["non_finite_vertices"] = r.nonFiniteVertices;
    f["grid_resolution"] = mesherOptions.gridResolution;
    f["tolerance"] = options.tolerance;
    f["peak_rss_bytes"] = peakResidentBytes();
    stats["frames"].push_back(std::move(f));

    if (r.nonFiniteVertices > 0)
      warn("frame " + std::to_string(k) + ": " + std::to_string(r.nonFiniteVertices) +
           " triangle corners have a non-finite irradiance (the backprojection could not be rebuilt there)");
    char line[256];
    std::snprintf(line, sizeof line, "run: frame %d: %.3f s, %zu surfaces, %lld faces, %zu triangles\n", k,
                  seconds, mesher.surfaces().size(), faces, lit.triangles.size());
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
