// penumbra-batch probe SCENE --frame K --points POINTS.csv [--out RESULT.csv]
// [--method reference]: exact irradiance at given sensor points (contract §2).

#include <iostream>
#include <vector>

#include "AtomicOutput.h"
#include "BatchCommands.h"
#include "BatchCommon.h"
#include "irradiance/ReferenceIrradiance.h"
#include "scene/ProbePoints.h"
#include "scene/SceneError.h"

namespace penumbra::batch {

int runProbe(const ProbeOptions& options) {
  if (options.method != "reference")
    throw UnsupportedError("penumbra-batch probe: method '" + options.method +
                           "' is not available (only 'reference')");
  const Scene scene = loadSceneReportingWarnings(options.scene);
  checkFrame(scene, options.frame);
  const FrameGeometry frame = scene.frame(options.frame);

  const std::vector<ProbePoint> points = readProbePoints(options.points);
  validateProbePoints(points, frame, scene.size, options.points);

  // Everything is computed before anything is written.
  const ReferenceIrradiance reference(scene, frame);
  std::vector<double> irradiance;
  irradiance.reserve(points.size());
  for (const ProbePoint& p : points) irradiance.push_back(reference.irradiance(p.position, p.polygonId));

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
