// penumbra-batch probe SCENE --frame K --points POINTS.csv [--out RESULT.csv]
// [--method mesh|reference]: exact irradiance at given sensor points
// (contract §2). `mesh` builds the frame's discontinuity mesh with every
// face's backprojection once, through the batch's filter pipeline, and
// evaluates each point from its face; `reference` clips every occluder at
// every point.

#include <iostream>
#include <vector>

#include "AtomicOutput.h"
#include "BatchPipeline.h"
#include "vtkPenumbraShadowState.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/ShadowSolution.h"
#include "scene/ProbePoints.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

int runProbe(const ProbeOptions& options) {
  if (options.method != "mesh" && options.method != "reference")
    throw UnsupportedError("penumbra-batch probe: method '" + options.method +
                           "' is not available ('mesh' or 'reference')");
  const Scene scene = loadSceneReportingWarnings(options.scene);
  checkFrame(scene, options.frame);
  const FrameGeometry frame = scene.frame(options.frame);

  const std::vector<ProbePoint> points = readProbePoints(options.points);
  validateProbePoints(points, frame, scene.size, options.points);

  // Everything is computed before anything is written.
  std::vector<double> irradiance;
  irradiance.reserve(points.size());
  if (options.method == "mesh") {
    // One frame, never updated: nothing only an update reads is built.
    BatchPipeline pipeline(options.scene, 15, 0.0, "", "", false, true, false, /*incrementalUpdates=*/false);
    pipeline.solve(options.frame, true);
    const ShadowSolution& solution = *pipeline.state()->GetSolution();
    for (const ProbePoint& p : points) irradiance.push_back(solution.irradiance(p.position, p.polygonId));
  } else {
    const ReferenceIrradiance reference(scene, frame);
    for (const ProbePoint& p : points) irradiance.push_back(reference.irradiance(p.position, p.polygonId));
  }

  if (options.out.empty()) {
    writeProbeResults(std::cout, points, irradiance);
    std::cout.flush();
    if (!std::cout) throw InputError("standard output: writing the result failed");
  } else {
    AtomicFile out(options.out);
    writeProbeResults(out.stream(), points, irradiance);
    out.commit();
  }
  return 0;
}

}  // namespace penumbra::batch
