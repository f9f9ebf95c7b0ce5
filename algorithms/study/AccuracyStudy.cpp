#include "study/AccuracyStudy.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "irradiance/ReferenceIrradiance.h"
#include "meshing/Refinement.h"
#include "meshing/ShadowSolution.h"
#include "sampling/MonteCarloIrradiance.h"
#include "sampling/SensorGrid.h"
#include "scene/SceneError.h"
#include "study/StudyPoints.h"
#include "study/TriangleLocator.h"
#include "study/UniformMesh.h"

namespace penumbra::study {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

long long peakResidentBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return -1;
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux: KiB
}

long long trianglesBytes(std::size_t count) { return static_cast<long long>(count * sizeof(LitTriangle)); }

struct PointSet {
  std::string name;
  std::vector<StudyPoint> points;
  std::vector<double> truth;  ///< the reference at each point
};

template <class Evaluate>
std::vector<double> evaluateAll(const std::vector<StudyPoint>& points, Evaluate&& evaluate) {
  std::vector<double> values;
  values.reserve(points.size());
  for (const StudyPoint& p : points) values.push_back(evaluate(p.position, p.polygonId));
  return values;
}

/// The largest polygon facing up (normal.z > 0.9); -1 when none does.
int largestUpwardPolygon(const FrameGeometry& frame) {
  int best = -1;
  double bestArea = 0.0;
  for (const ScenePolygon& polygon : frame.polygons) {
    if (polygon.normal.z <= 0.9) continue;
    Vec3 newell{0, 0, 0};
    for (std::size_t i = 0; i < polygon.vertices.size(); ++i)
      newell += cross(polygon.vertices[i], polygon.vertices[(i + 1) % polygon.vertices.size()]);
    const double area = 0.5 * norm(newell);
    if (area > bestArea) { bestArea = area; best = polygon.id; }
  }
  return best;
}

template <class T>
T nearestTo(const std::vector<T>& values, double target, bool logScale) {
  T best = values.front();
  for (T v : values) {
    const double d = logScale ? std::abs(std::log(double(v) / target)) : std::abs(double(v) - target);
    const double e = logScale ? std::abs(std::log(double(best) / target)) : std::abs(double(best) - target);
    if (d < e) best = v;
  }
  return best;
}

}  // namespace

AccuracyStudyResult runAccuracyStudy(const Scene& scene, const AccuracyStudyOptions& options) {
  const int frames = scene.frameCount();
  const int first = options.firstFrame;
  const int last = options.lastFrame >= 0 ? options.lastFrame : std::min(first + 1, frames - 1);
  if (first < 0 || first >= frames || last < first || last >= frames)
    throw InputError(scene.filePath + ": frames " + std::to_string(first) + ":" + std::to_string(last) +
                     " are not frames of the scene (it has " + std::to_string(frames) + ")");
  if (options.probePoints < 1 || options.boundaryPoints < 0 || options.vertexPoints < 1)
    throw InputError("accuracy study: point counts must be positive");
  for (double t : options.tolerances)
    if (!(t > 0.0) || !std::isfinite(t)) throw InputError("accuracy study: tolerances must be > 0");
  for (double s : options.uniformSpacings)
    if (!(s > 0.0) || !std::isfinite(s)) throw InputError("accuracy study: uniform spacings must be > 0 m");
  for (int r : options.raysPerPoint)
    if (r < 1) throw InputError("accuracy study: rays per point must be >= 1");

  AccuracyStudyResult result;
  result.scene = scene.filePath;
  const int frameCount = last - first + 1;
  // Stages per frame, for the progress fraction.
  const double stagesPerFrame = 6.0;
  auto report = [&](int k, double stage, const std::string& what) {
    if (!options.progress) return;
    const double fraction = (static_cast<double>(k - first) + stage / stagesPerFrame) / frameCount;
    if (!options.progress("frame " + std::to_string(k) + ": " + what, std::min(fraction, 1.0)))
      throw OperationCancelled("accuracy study: cancelled");
  };
  // A progress callback for the long calls inside one stage, which spans
  // `width` stages from `stage`.
  auto cancelled = [&](int k, double stage, const std::string& what, double width = 0.5) {
    return [&, k, stage, what, width](double f) {
      if (!options.progress) return true;
      const double fraction = (static_cast<double>(k - first) + (stage + width * f) / stagesPerFrame) / frameCount;
      return options.progress("frame " + std::to_string(k) + ": " + what, std::min(fraction, 1.0));
    };
  };

  MesherOptions mesherOptions;
  mesherOptions.gridResolution = {options.gridResolution, options.gridResolution, options.gridResolution};

  report(first, 0, "exact mesh from scratch");
  auto start = Clock::now();
  MesherOptions firstBuild = mesherOptions;
  firstBuild.progress = cancelled(first, 0, "exact mesh from scratch");
  ShadowSolution solution(scene, scene.frame(first), firstBuild);
  const double firstBuildSeconds = secondsSince(start);

  // Lit triangles per polygon across frames: tolerance 0 is the exact mesh
  // as it is output (the constrained triangulation), the others refined.
  LightingCache exactLighting;
  std::vector<LightingCache> refinedLighting(options.tolerances.size());

  for (int k = first; k <= last; ++k) {
    const FrameGeometry frame = scene.frame(k);
    FrameSummary summary;
    summary.frame = k;

    // --- exact mesh: incremental (k > first) and from scratch -----------
    double meshSeconds = firstBuildSeconds;
    const std::vector<int>* changed = nullptr;
    if (k > first) {
      report(k, 0, "exact mesh, incremental update");
      start = Clock::now();
      const UpdateReport& update = solution.update(frame);
      meshSeconds = secondsSince(start);
      summary.incremental = update.incremental;
      if (update.incremental) changed = &update.relitReceivers;
    }
    RefinementOptions exactOptions;
    exactOptions.tolerance = 0.0;
    start = Clock::now();
    const RefinedLighting exactLit = exactLighting.update(solution, exactOptions, changed);
    const double exactLightingSeconds = secondsSince(start);
    if (k == first) {
      result.sceneMaximum = 0.0;
      for (const LitTriangle& t : exactLit.triangles)
        for (double e : t.irradiance)
          if (std::isfinite(e)) result.sceneMaximum = std::max(result.sceneMaximum, e);
      if (!(result.sceneMaximum > 0.0))
        throw InputError(scene.filePath + ": frame " + std::to_string(k) +
                         ": no light reaches any polygon, errors relative to the maximum are undefined");
    }
    const double scale = result.sceneMaximum;
    const double exactFrameSeconds = meshSeconds + exactLightingSeconds;

    // From scratch at a later frame: a second solution, kept until its
    // values are measured too (they must equal the incremental ones).
    double fullSeconds = -1.0;
    std::unique_ptr<ShadowSolution> full;
    std::vector<LitTriangle> fullLit;
    if (k == first) {
      fullSeconds = exactFrameSeconds;
    } else if (options.fullEveryFrame) {
      report(k, 0.5, "exact mesh from scratch");
      start = Clock::now();
      MesherOptions fullBuild = mesherOptions;
      fullBuild.progress = cancelled(k, 0.5, "exact mesh from scratch");
      full = std::make_unique<ShadowSolution>(scene, frame, fullBuild);
      fullLit = full->litTriangles();
      fullSeconds = secondsSince(start);
    }

    const std::vector<StudyPoint> vertices = meshVertices(exactLit.triangles);
    summary.meshVertices = static_cast<long long>(vertices.size());
    summary.meshTriangles = static_cast<long long>(exactLit.triangles.size());
    result.frames.push_back(summary);
    const double vertexCount = static_cast<double>(vertices.size());

    // --- the points and their truth ---------------------------------------
    report(k, 1, "points and brute-force reference");
    const std::uint64_t frameSeed = options.seed * 1000003ull + static_cast<std::uint64_t>(k);
    std::vector<PointSet> sets(3);
    sets[0].name = "probe";
    sets[0].points = randomPointsOnPolygons(frame, options.probePoints, frameSeed);
    sets[1].name = "boundary";
    sets[1].points = pointsNearDiscontinuityEdges(frame, exactLit.triangles, options.boundaryPoints,
                                                  options.boundaryDistance * scene.size, frameSeed + 1);
    sets[2].name = "vertices";
    sets[2].points = sampleOf(vertices, options.vertexPoints, frameSeed + 2);
    // Exact vertex values of the sample, as each mesh gives them (the
    // triangle corner there).
    auto vertexValues = [&](const std::vector<LitTriangle>& triangles) {
      const TriangleLocator locator(frame, triangles);
      std::vector<double> values;
      for (const StudyPoint& p : sets[2].points) values.push_back(locator.interpolate(p.position, p.polygonId));
      return values;
    };

    auto addRow = [&](const std::string& method, const std::string& parameterName, double parameter,
                      const PointSet& set, const std::vector<double>& values, double seconds,
                      double secondsPerFrame, long long bytes) {
      StudyRow row;
      row.frame = k;
      row.method = method;
      row.parameterName = parameterName;
      row.parameter = parameter;
      row.pointSet = set.name;
      row.error = relativeErrors(values, set.truth, scale);
      row.seconds = seconds;
      row.secondsPerFrame = secondsPerFrame;
      row.resultBytes = bytes;
      row.peakRssBytes = peakResidentBytes();
      result.rows.push_back(row);
    };

    const ReferenceIrradiance reference(scene, frame);
    for (PointSet& set : sets) {
      if (set.points.empty()) continue;
      start = Clock::now();
      set.truth = evaluateAll(set.points, [&](const Vec3& p, int id) { return reference.irradiance(p, id); });
      const double seconds = secondsSince(start);
      addRow("reference", "", 0.0, set, set.truth, seconds,
             seconds / static_cast<double>(set.points.size()) * vertexCount,
             static_cast<long long>(set.points.size() * sizeof(double)));
    }

    // --- exact mesh: its values against the reference ---------------------
    report(k, 2, "exact mesh values");
    const long long exactBytes = trianglesBytes(exactLit.triangles.size());
    auto exactValues = [&](const ShadowSolution& s, const std::vector<LitTriangle>& triangles, const PointSet& set) {
      if (set.name == "vertices") return vertexValues(triangles);
      return evaluateAll(set.points, [&](const Vec3& p, int id) { return s.irradiance(p, id); });
    };
    for (const PointSet& set : sets) {
      if (set.points.empty()) continue;
      const std::vector<double> values = exactValues(solution, exactLit.triangles, set);
      if (k > first) addRow("exact-incremental", "", 0.0, set, values, exactFrameSeconds, exactFrameSeconds, exactBytes);
      if (k == first) addRow("exact-full", "", 0.0, set, values, fullSeconds, fullSeconds, exactBytes);
      if (full)
        addRow("exact-full", "", 0.0, set, exactValues(*full, fullLit, set), fullSeconds, fullSeconds,
               trianglesBytes(fullLit.size()));
    }
    full.reset();

    // --- refined mesh, interpolated inside faces ---------------------------
    report(k, 2.5, "refined meshes");
    std::vector<RefinedLighting> refinedKept(options.tolerances.size());
    for (std::size_t i = 0; i < options.tolerances.size(); ++i) {
      RefinementOptions refinement;
      refinement.tolerance = options.tolerances[i];
      refinement.referenceMaximum = scale;
      start = Clock::now();
      RefinedLighting refined = refinedLighting[i].update(solution, refinement, changed);
      const double seconds = meshSeconds + secondsSince(start);
      const TriangleLocator locator(frame, refined.triangles);
      for (const PointSet& set : sets) {
        if (set.points.empty() || set.name == "vertices") continue;  // its vertices are exact
        const auto values = evaluateAll(set.points, [&](const Vec3& p, int id) { return locator.interpolate(p, id); });
        addRow("refined", "tolerance", options.tolerances[i], set, values, seconds, seconds,
               trianglesBytes(refined.triangles.size()));
      }
      refinedKept[i] = std::move(refined);
    }

    // --- uniform meshes, reference values at their vertices ----------------
    std::vector<UniformMesh> uniformKept(options.uniformSpacings.size());
    const bool uniformHere = k == first || options.uniformEveryFrame || k == last;
    for (std::size_t i = 0; uniformHere && i < options.uniformSpacings.size(); ++i) {
      const double spacing = options.uniformSpacings[i];
      const double width = 1.0 / static_cast<double>(options.uniformSpacings.size());
      char what[64];
      std::snprintf(what, sizeof what, "uniform mesh %g m", spacing);
      report(k, 3 + width * static_cast<double>(i), what);
      start = Clock::now();
      UniformMesh uniform = buildUniformMesh(
          frame, spacing, [&](const Vec3& p, int id) { return reference.irradiance(p, id); },
          cancelled(k, 3 + width * static_cast<double>(i), what, width));
      const double seconds = secondsSince(start);
      const TriangleLocator locator(frame, uniform.triangles);
      for (const PointSet& set : sets) {
        if (set.points.empty() || set.name == "vertices") continue;
        const auto values = evaluateAll(set.points, [&](const Vec3& p, int id) { return locator.interpolate(p, id); });
        addRow("uniform", "spacing_m", spacing, set, values, seconds, seconds, trianglesBytes(uniform.triangles.size()));
      }
      uniformKept[i] = std::move(uniform);
    }

    // --- Monte Carlo ---------------------------------------------------------
    report(k, 4, "Monte Carlo");
    start = Clock::now();
    const MonteCarloIrradiance monteCarlo(scene, frame);
    const double accelerationSeconds = secondsSince(start);
    for (int rays : options.raysPerPoint) {
      for (const PointSet& set : sets) {
        if (set.points.empty()) continue;
        std::vector<double> values;
        values.reserve(set.points.size());
        start = Clock::now();
        for (std::size_t i = 0; i < set.points.size(); ++i) {
          const StudyPoint& p = set.points[i];
          values.push_back(monteCarlo.estimate(p.position, p.polygonId, rays, frameSeed * 7919u + i).mean);
        }
        const double seconds = secondsSince(start);
        addRow("monte-carlo", "rays_per_point", rays, set, values, seconds,
               accelerationSeconds + seconds / static_cast<double>(set.points.size()) * vertexCount,
               static_cast<long long>(set.points.size() * sizeof(double)));
      }
    }

    // --- images of the last frame --------------------------------------------
    if (k == last && options.imagePixels > 0) {
      const int polygonId = options.imagePolygon >= 0 ? options.imagePolygon : largestUpwardPolygon(frame);
      if (polygonId >= static_cast<int>(frame.polygons.size()))
        throw InputError(scene.filePath + ": image polygon " + std::to_string(polygonId) + " is not a polygon of the scene");
      if (polygonId >= 0) {
        report(k, 5, "images");
        const ScenePolygon& polygon = frame.polygons[static_cast<std::size_t>(polygonId)];
        double extent = 0.0;
        for (const Vec3& a : polygon.vertices)
          for (const Vec3& b : polygon.vertices) extent = std::max(extent, norm(a - b));
        const SensorGrid grid = layoutSensorGrid(polygon, extent / options.imagePixels);
        StudyImage& image = result.image;
        image.frame = k;
        image.polygonId = polygonId;
        image.columns = grid.columns;
        image.rows = grid.rows;
        std::vector<StudyPoint> pixels;
        for (const SensorGrid::Point& p : grid.points) {
          image.pixelOfPoint.push_back(grid.cellIndex(p));
          pixels.push_back({p.position, polygonId});
        }
        image.labels.push_back("exact");
        image.values.push_back(evaluateAll(pixels, [&](const Vec3& p, int id) { return solution.irradiance(p, id); }));
        if (!options.tolerances.empty()) {
          const double t = nearestTo(options.tolerances, 0.01, true);
          const std::size_t i = static_cast<std::size_t>(std::find(options.tolerances.begin(), options.tolerances.end(), t) - options.tolerances.begin());
          const TriangleLocator locator(frame, refinedKept[i].triangles);
          char label[64];
          std::snprintf(label, sizeof label, "refined %g %%", 100.0 * t);
          image.labels.push_back(label);
          image.values.push_back(evaluateAll(pixels, [&](const Vec3& p, int id) { return locator.interpolate(p, id); }));
        }
        if (!options.uniformSpacings.empty()) {
          const double s = nearestTo(options.uniformSpacings, 0.1, true);
          const std::size_t i = static_cast<std::size_t>(std::find(options.uniformSpacings.begin(), options.uniformSpacings.end(), s) - options.uniformSpacings.begin());
          const TriangleLocator locator(frame, uniformKept[i].triangles);
          char label[64];
          std::snprintf(label, sizeof label, "uniform %g m", s);
          image.labels.push_back(label);
          image.values.push_back(evaluateAll(pixels, [&](const Vec3& p, int id) { return locator.interpolate(p, id); }));
        }
        if (!options.raysPerPoint.empty()) {
          const int rays = nearestTo(options.raysPerPoint, 256.0, true);
          image.labels.push_back("Monte Carlo " + std::to_string(rays) + " rays");
          std::vector<double> values;
          for (std::size_t i = 0; i < pixels.size(); ++i)
            values.push_back(monteCarlo.estimate(pixels[i].position, polygonId, rays, frameSeed * 104729u + i).mean);
          image.values.push_back(std::move(values));
        }
      }
    }
  }
  if (options.progress) options.progress("done", 1.0);
  return result;
}

}  // namespace penumbra::study
