#pragma once
// What accuracy costs in time (issue 7): for the frames of one scene, every
// way this project has to light it, measured on the same points in the same
// run against the brute-force exact reference (irradiance/ReferenceIrradiance):
//
//   exact-incremental  the discontinuity mesh moved by the paper's update,
//                      vertex values exact, exact anywhere by the face's
//                      backprojection (frames after the first);
//   exact-full         the same mesh built from scratch;
//   refined            linear interpolation inside faces of the mesh refined
//                      to a tolerance (meshing/Refinement.h, kept across
//                      frames by a LightingCache, as the app does);
//   uniform            a regular mesh per polygon, exact (reference) values
//                      at its vertices, linear in between (UniformMesh.h);
//   monte-carlo        Embree shadow rays, stratified over the lights;
//   reference          the brute-force exact path itself (the truth: its
//                      error is 0 by definition; its time is what matters).
//
// Point sets: "probe" (random over all polygons), "boundary" (near the
// mesh's discontinuity edges) and "vertices" (a sample of the mesh's
// vertices). Errors are relative to the scene maximum: the largest exact
// vertex irradiance of the first frame.
//
// Time per frame: for a mesh, the wall time to produce it with its vertex
// values (mesh, backprojections, lit triangles, refinement); for a point
// method (monte-carlo, reference), the measured time per point times the
// number of vertices of the frame's exact mesh (plus Monte Carlo's ray
// acceleration structure), i.e. what values at as many points as the mesh
// has would cost. Everything runs on one thread.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/Scene.h"
#include "study/ErrorStatistics.h"

namespace penumbra::study {

struct AccuracyStudyOptions {
  int firstFrame = 0;
  int lastFrame = -1;  ///< -1: firstFrame + 1 when the scene has it, else firstFrame
  int probePoints = 1000;
  int boundaryPoints = 1000;
  int vertexPoints = 1000;  ///< mesh vertices sampled for the vertex errors
  std::vector<double> tolerances{0.1, 0.03, 0.01, 0.003, 0.001};
  std::vector<double> uniformSpacings{0.4, 0.2, 0.1};  ///< metres
  std::vector<int> raysPerPoint{16, 64, 256, 1024, 4096};   ///< all lights together
  int gridResolution = 15;
  /// Also build every later frame from scratch (exact-full at each frame).
  bool fullEveryFrame = true;
  /// Uniform meshes at every frame; false: at the first and the last only (their
  /// vertices take the slow reference path, and their cost and error hardly
  /// depend on the frame).
  bool uniformEveryFrame = false;
  /// Boundary points lie within this fraction of the scene size of an edge.
  double boundaryDistance = 0.005;
  std::uint64_t seed = 1;
  /// Pixels along the longer side of the image polygon; 0: no images.
  int imagePixels = 120;
  /// The polygon of the images; -1: the largest polygon facing up.
  int imagePolygon = -1;
  /// Called with a stage name and the fraction of the study done (0 to 1);
  /// returning false stops with OperationCancelled.
  std::function<bool(const std::string&, double)> progress;
};

struct StudyRow {
  int frame = 0;
  std::string method;         ///< see the header comment
  std::string parameterName;  ///< "tolerance", "spacing_m", "rays_per_point" or ""
  double parameter = 0.0;
  std::string pointSet;       ///< "probe", "boundary" or "vertices"
  ErrorStatistics error;
  double seconds = 0.0;          ///< measured for this row's points (point methods) or the mesh
  double secondsPerFrame = 0.0;  ///< see the header comment
  long long resultBytes = 0;     ///< the method's output (triangles or values)
  long long peakRssBytes = 0;    ///< of the process when the row was measured
};

/// One frame's irradiance on one polygon, on a raster, for a few methods.
struct StudyImage {
  int frame = 0;
  int polygonId = -1;
  int columns = 0, rows = 0;
  std::vector<int> pixelOfPoint;        ///< row-major raster index per point
  std::vector<std::string> labels;      ///< "exact", then one per method
  std::vector<std::vector<double>> values;  ///< per label, per point
};

struct FrameSummary {
  int frame = 0;
  long long meshVertices = 0;
  long long meshTriangles = 0;
  bool incremental = false;  ///< the exact-incremental update went incremental
};

struct AccuracyStudyResult {
  std::string scene;
  double sceneMaximum = 0.0;  ///< W·m⁻², the errors' scale
  std::vector<StudyRow> rows;
  std::vector<FrameSummary> frames;
  StudyImage image;  ///< polygonId -1 when none was drawn
};

/// Throws InputError (scene/SceneError.h) for frames the scene does not
/// have or options out of range, OperationCancelled when progress says stop.
AccuracyStudyResult runAccuracyStudy(const Scene& scene, const AccuracyStudyOptions& options);

}  // namespace penumbra::study
