#pragma once
// The exact lighting of one frame on its complete discontinuity mesh: every
// face of every receiver gets its backprojection (the labelled visible part
// of each light), and irradiance anywhere on a face comes from rebuilding
// that backprojection at the point (irradiance/AspectEvaluation.h).
//
// How a face gets its backprojection: propagated across the mesh from one
// seeded face by the events on the edges (meshing/BackprojectionPropagation.h,
// Drettakis–Fiume), or, with BackprojectionMethod::Seed, the reference
// clipping at one interior point of every face.

#include <array>
#include <memory>
#include <vector>

#include "irradiance/ReferenceIrradiance.h"
#include "meshing/BackprojectionPropagation.h"
#include "mesh/FaceTriangulation.h"
#include "meshing/DiscontinuityMesher.h"
#include "meshing/UpdateReport.h"

namespace penumbra {

/// A triangle of the output mesh with exact irradiance at its corners,
/// evaluated from its face's backprojection (limits from inside the face).
struct LitTriangle {
  int polygonId = -1;
  int frameFaceId = -1;  ///< unique within the frame (the contract's FaceId)
  std::array<Vec3, 3> corners;
  std::array<double, 3> irradiance{};
};

class ShadowSolution {
 public:
  /// Builds the mesh (DiscontinuityMesher) and every face's backprojection.
  /// The frame is copied: the solution follows the scene through update().
  ShadowSolution(const Scene& scene, const FrameGeometry& frame, MesherOptions options = {});
  ~ShadowSolution();

  /// Moves the solution to `next` (another frame of the same scene): the
  /// paper's incremental update of the mesh (DiscontinuityMesher::update),
  /// then backprojections rebuilt in the modified faces only. The result
  /// equals a ShadowSolution built from scratch for `next`.
  const UpdateReport& update(const FrameGeometry& next);
  /// The report of the last update() (an empty, non-incremental one before).
  const UpdateReport& lastUpdate() const;
  const FrameGeometry& frame() const;

  const DiscontinuityMesher& mesher() const;
  const std::vector<SolvedFace>& faces() const;
  /// The face `faceId` of polygon `polygonId`'s mesh, or null (no such face).
  const SolvedFace* solvedFace(int polygonId, int faceId) const;

  /// Exact irradiance at p on the front of polygon `polygonId`: the face
  /// containing p, its backprojection rebuilt at p. Points on mesh edges or
  /// vertices, and points where the face's backprojection does not rebuild
  /// validly, take the reference path.
  double irradiance(const Vec3& p, int polygonId) const;

  /// Irradiance of one face's backprojection at p (p in that closed face).
  double faceIrradiance(const SolvedFace& face, const Vec3& p) const;
  /// The same at a point of the face's boundary (`corner`, exact, in the
  /// chart of the face's polygon): where the backprojection does not rebuild
  /// validly there (region vertices meet), on a contact edge the value a hair
  /// (1e-9 of the way) towards `inside`, a point inside the face (the limit
  /// from inside), elsewhere the agreeing value of the other faces around
  /// it, before the reference path.
  double faceIrradiance(const SolvedFace& face, const ExactPoint2& corner, const Vec3& inside) const;

  /// Every face triangulated (constrained, inside the face only), corners lit.
  std::vector<LitTriangle> litTriangles() const;

  double secondsBackprojection() const;
  /// How the last build or update got its faces' backprojections.
  const BackprojectionCounts& backprojectionCounts() const;

  /// Evaluations so far that could not use the face's backprojection at the
  /// point itself: corners on contact edges evaluated a hair inside their
  /// face, and points that fell back to the reference path (the face's
  /// aspect did not rebuild there validly in doubles, or the mesh is
  /// incomplete there).
  int nudgedCorners() const;
  /// Corners valued by the other faces around them (at least two, agreeing)
  /// because their own face's backprojection did not rebuild there.
  int neighbourCorners() const;
  int referenceFallbacks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
