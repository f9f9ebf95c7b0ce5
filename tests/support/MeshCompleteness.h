#pragma once
// The definition of a complete discontinuity mesh as a test: inside each face
// the labelled backprojection (aspect) from the reference path is the same at
// random interior points (meshing/MeshChecks.h does the sampling).

#include <sstream>
#include <string>
#include <vector>

#include "meshing/MeshChecks.h"

namespace penumbra::test {

struct CompletenessReport {
  int faces = 0;
  int inconsistentFaces = 0;
  int narrowFaces = 0;  ///< not probed: no triangle wider than 1e-6 of the mesh's extent
  int bandSamples = 0;  ///< samples left out: within the chord band of an EEE edge
  std::vector<std::string> examples;  ///< a few descriptions of inconsistent faces
};

/// checkMeshCompleteness, with the first few inconsistent faces described.
inline CompletenessReport checkCompleteness(const ReceiverMesh& mesh, const ReferenceIrradiance& reference,
                                            int lights, int samples, unsigned seed, const Box3* within = nullptr,
                                            double chordBand = 0.0) {
  const CompletenessCheck check = checkMeshCompleteness(mesh, reference, lights, samples, seed, within, chordBand);
  CompletenessReport report;
  report.faces = check.faces;
  report.inconsistentFaces = static_cast<int>(check.inconsistent.size());
  report.narrowFaces = check.narrowFaces;
  report.bandSamples = check.bandSamples;
  for (const FaceWithTwoAspects& face : check.inconsistent) {
    if (report.examples.size() >= 5) break;
    std::ostringstream out;
    out << "polygon " << face.polygonId << " face " << face.faceId << " at " << face.other << "\n  "
        << face.firstAspect << "\n  vs\n  " << face.otherAspect;
    report.examples.push_back(out.str());
  }
  return report;
}

}  // namespace penumbra::test
