// penumbra-soak: a long random-motion run of the incremental update (issue 8,
// item 5). A box wanders over a small room by a random walk (translations,
// turns, the odd scale, now and then into contact with the static box or
// through it) for N frames; every frame is an incremental update of the one
// before. Every --check frames, and at the last frame, the solution is
// compared with a full build of that frame (exact edges and event kinds, face
// counts, every face's irradiance at its interior point to 1e-9 of the
// maximum). The resident set is printed at frame 100 and at the end, so that
// growth frame over frame shows. Exit 0 only when every check passed.
//
//   penumbra-soak [--frames N] [--check K] [--seed S]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <malloc.h>  // glibc mallinfo2: the heap in use

#include "MeshComparison.h"

namespace {

using namespace penumbra;
using robustness::compareWithFull;

std::vector<Vec3> rect(double x0, double y0, double x1, double y1, double z, bool up) {
  if (up) return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

std::vector<std::vector<Vec3>> box(Vec3 lo, Vec3 hi) {
  return {rect(lo.x, lo.y, hi.x, hi.y, hi.z, true),
          rect(lo.x, lo.y, hi.x, hi.y, lo.z, false),
          {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}},
          {{hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}},
          {{lo.x, hi.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}},
          {{hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}}};
}

/// Light, floor, a static box and a dynamic box with `frames` poses of a
/// bounded random walk.
Scene soakScene(int frames, unsigned seed) {
  Scene scene;
  scene.filePath = "penumbra-soak";
  scene.lights.push_back({"panel", rect(-0.4, -0.3, 0.4, 0.3, 2.0, false), 50.0});
  auto addObject = [&](const std::string& name, std::vector<std::vector<Vec3>> polygons) {
    SceneObject o;
    o.name = name;
    o.polygons = std::move(polygons);
    o.firstPolygonId = scene.polygonCount();
    scene.objects.push_back(std::move(o));
  };
  addObject("floor", {rect(-2, -2, 2, 2, 0.0, true)});
  addObject("static-box", box({0.3, -0.4, 0.0}, {0.6, -0.1, 0.3}));
  addObject("moving-box", box({-0.06, -0.06, 0.9}, {0.06, 0.06, 1.0}));
  SceneObject& moving = scene.objects.back();
  moving.dynamic = true;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Vec3 at{0, 0, -0.7};  // low over the floor: a box near the light would shade every face
  double degrees = 0.0;
  for (int k = 0; k < frames; ++k) {
    RigidScaleTransform t;
    if (k > 0) {
      at += Vec3{0.04 * unit(random), 0.04 * unit(random), 0.03 * unit(random)};
      // Stay over the floor and under the light: x, y in ±0.9, the box between z = 0 and 0.5.
      at = {std::clamp(at.x, -0.9, 0.9), std::clamp(at.y, -0.9, 0.9), std::clamp(at.z, -0.9, -0.5)};
      degrees += 6.0 * unit(random);
    }
    t.translate = at;
    t.rotationDegrees = degrees;
    if (k % 97 == 50) t.scale = {1.0 + 0.2 * unit(random), 1.0 + 0.2 * unit(random), 1.0};
    if (k % 211 == 105) t.translate = {0.45, -0.25, -0.6};  // resting on the static box's top (z 0.3)
    moving.poses.push_back(t);
  }
  scene.size = scene.computeSize();
  return scene;
}

struct Memory {
  long residentKiB = 0, peakKiB = 0;
  /// Bytes the program holds in malloc's heap (glibc mallinfo2): what a
  /// leak grows; the resident set also counts freed memory malloc keeps.
  long heapInUseKiB = 0;
};

Memory memory() {
  Memory m;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) m.residentKiB = std::atol(line.c_str() + 6);
    if (line.rfind("VmHWM:", 0) == 0) m.peakKiB = std::atol(line.c_str() + 6);
  }
  const struct mallinfo2 heap = mallinfo2();
  m.heapInUseKiB = static_cast<long>((heap.uordblks + heap.hblkhd) / 1024);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 10000, check = 1000;
  unsigned seed = 20261213;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--check")) check = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::strtoul(argv[i + 1], nullptr, 10));
    else {
      std::fprintf(stderr, "error: penumbra-soak: unknown option '%s'\n", argv[i]);
      return 2;
    }
  }
  if (frames < 2 || check < 1) {
    std::fprintf(stderr, "error: penumbra-soak: --frames must be >= 2 and --check >= 1\n");
    return 2;
  }
  const Scene scene = soakScene(frames, seed);
  const auto start = std::chrono::steady_clock::now();
  ShadowSolution solution(scene, scene.frame(0));
  int checks = 0, notIncremental = 0;
  // Update time by step since the last report, to see where a frame goes.
  double staticVisibility = 0.0, dynamicSurfaces = 0.0, backprojection = 0.0, total = 0.0;
  Memory at100;
  for (int k = 1; k < frames; ++k) {
    const UpdateReport& report = solution.update(scene.frame(k));
    if (!report.incremental) {
      ++notIncremental;
      std::fprintf(stderr, "warning: frame %d: not incremental: %s\n", k, report.reason.c_str());
    }
    staticVisibility += report.secondsStaticVisibility;
    dynamicSurfaces += report.secondsDynamicSurfaces;
    backprojection += report.secondsBackprojection;
    total += report.secondsTotal;
    if (report.piecesOutsideVolume != 0) {
      std::fprintf(stderr, "error: penumbra-soak: frame %d: %d pieces outside the motion volume\n", k,
                   report.piecesOutsideVolume);
      return 1;
    }
    if (k == 100 || (k == frames - 1 && frames <= 100)) at100 = memory();
    if (k % check == 0 || k == frames - 1) {
      const std::string difference = compareWithFull(scene, solution);
      ++checks;
      if (!difference.empty()) {
        std::fprintf(stderr, "error: penumbra-soak: frame %d (seed %u): incremental != full: %s\n", k, seed,
                     difference.c_str());
        return 1;
      }
      const Memory m = memory();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("frame %d: incremental == full; RSS %ld KiB (peak %ld KiB), heap in use %ld KiB, %.1f s; updates "
                  "since the last report %.1f s (static visibility %.1f, dynamic surfaces %.1f, backprojections %.1f)\n",
                  k, m.residentKiB, m.peakKiB, m.heapInUseKiB, seconds, total, staticVisibility, dynamicSurfaces,
                  backprojection);
      // What the solution holds, to tell growth of the structures from growth of the heap.
      std::size_t removed = 0, intersections = 0, edges = 0;
      for (const DiscontinuitySurface& surface : solution.mesher().surfaces()) {
        removed += surface.removed;
        intersections += surface.intersections.size();
      }
      for (const ReceiverMesh& mesh : solution.mesher().meshes()) edges += mesh.edgeCount();
      std::printf("  holds: %zu surface slots (%zu free), %zu stored intersections, %zu mesh edges, %zu faces; "
                  "voxel surface lists %zu B, intersection lists %zu B\n",
                  solution.mesher().surfaces().size(), removed, intersections, edges, solution.faces().size(),
                  static_cast<std::size_t>(report.voxelSurfaceListBytes),
                  static_cast<std::size_t>(report.intersectionListBytes));
      staticVisibility = dynamicSurfaces = backprojection = total = 0.0;
      std::fflush(stdout);
    }
  }
  const Memory end = memory();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %d frames (seed %u), %d compared with a full build, all equal; %d not incremental\n", frames,
              seed, checks, notIncremental);
  std::printf("soak: RSS at frame %d: %ld KiB (peak %ld KiB, heap in use %ld KiB); at frame %d: %ld KiB (peak %ld "
              "KiB, heap in use %ld KiB); %.1f s\n",
              std::min(100, frames - 1), at100.residentKiB, at100.peakKiB, at100.heapInUseKiB, frames - 1,
              end.residentKiB, end.peakKiB, end.heapInUseKiB, seconds);
  return 0;
}
