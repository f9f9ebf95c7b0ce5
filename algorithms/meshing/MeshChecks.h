#pragma once
// Two checks of a frame's solution against the exact reference, for tests
// and for `penumbra-batch check`:
// - completeness of the discontinuity mesh: inside each face the labelled
//   backprojection (aspect) of the reference is the same at random interior
//   points (a face holding two aspects lacks an event between them);
// - the propagated backprojections: every face's aspects against the whole
//   clipping at the point the face was solved at.

#include <string>
#include <vector>

#include "geometry/Vec3.h"
#include "irradiance/ReferenceIrradiance.h"
#include "mesh/ReceiverMesh.h"
#include "meshing/ShadowSolution.h"
#include "scene/Scene.h"

namespace penumbra {

/// The aspects (VisibleRegion::aspectKey) of lights 0 … lights−1 at p on
/// polygon `receiver`, each followed by '|'.
std::string aspectsAt(const ReferenceIrradiance& reference, int lights, const Vec3& p, int receiver);

/// A face whose aspect at one sample differs from that at its first sample.
struct FaceWithTwoAspects {
  int polygonId = -1;
  int faceId = -1;
  Vec3 first, other;  ///< the two sample points
  std::string firstAspect, otherAspect;  ///< VisibleRegion::aspectKey of every light, joined by '|'
};

struct CompletenessCheck {
  int faces = 0;  ///< faces probed
  int narrowFaces = 0;  ///< not probed: no triangle wider than 1e-6 of the mesh's extent
  int bandSamples = 0;  ///< samples left out: within the chord band of an EEE edge of their face
  std::vector<FaceWithTwoAspects> inconsistent;
};

/// Samples `samples` points per face of `mesh` (random points of random
/// triangles of the face's triangulation, away from their edges; `seed`
/// fixes them) and compares the aspects of all `lights` there. With
/// `within`, only faces with a triangle whose centroid lies in it. A
/// curved EEE trace is a polyline whose chords stray from the curve by up
/// to the chord tolerance: samples closer than `chordBand` (in the mesh's
/// chart) to an EEE edge of their face are left out, their aspect may be
/// the neighbour's.
CompletenessCheck checkMeshCompleteness(const ReceiverMesh& mesh, const ReferenceIrradiance& reference, int lights,
                                        int samples, unsigned seed, const Box3* within = nullptr,
                                        double chordBand = 0.0);

/// One face's aspect of one light that differs from the whole clipping.
struct AspectDifference {
  int polygonId = -1;
  int faceId = -1;
  int light = -1;
  Vec3 point;  ///< where the face was solved
  double propagated = 0.0, clipped = 0.0;  ///< irradiance of the light, W/m²
  bool keyDiffers = false;
  bool nearChord = false;  ///< the point lies within the chord band of an EEE edge of the face
  std::string propagatedKey, clippedKey;
};

struct PropagationCheck {
  int aspects = 0;
  int keyDifferences = 0;
  int valueDifferences = 0;  ///< more than 1e-9 of the largest aspect's value apart
  int nearChord = 0;  ///< differences at points within the chord band (the clipping may see the neighbour's aspect)
  std::vector<AspectDifference> differences;
};

/// Every face's backprojections of `solution` against the whole clipping
/// at the point it was solved at (only the faces of `receivers`, if given);
/// differences at points closer than `chordBand` to an EEE edge of their
/// face are flagged (see checkMeshCompleteness).
PropagationCheck checkAgainstWholeClipping(const Scene& scene, const ShadowSolution& solution,
                                           const std::vector<int>* receivers = nullptr, double chordBand = 0.0);

}  // namespace penumbra
