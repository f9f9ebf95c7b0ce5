#pragma once
// The complete discontinuity mesh of one frame, from scratch (paper §2.2,
// §3.1, §3.3): the scene's polygons in the regular grid, every discontinuity
// surface of every light enumerated with its tangency tests, cast through the
// grid with 2D visibility, and the visible pieces inserted into each
// receiver's planar mesh with their provenance.
//
// Families: EV with the vertex on the light, EV with the edge on the light,
// non-emitter EV, EEE with a light edge (general, and degenerate to a pencil
// in an occluder face's plane), horizon events (a receiver's plane cutting a
// light), contact D0 edges.
// Not done yet (stated, not hidden): EEE with three occluder edges (type 5);
// on the default scene 8 of 871 faces still show two aspects for that reason
// (measured by the completeness check of tests/support/MeshCompleteness.h).
// EEE visibility ends are bisected to the chord tolerance, not exact.

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "events/PencilCasting.h"
#include "grid/UniformGrid.h"
#include "meshing/UpdateReport.h"
#include "mesh/ReceiverMesh.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

struct MesherOptions {
  /// Voxels per axis of the regular grid (the paper uses 15×15×15).
  std::array<int, 3> gridResolution{15, 15, 15};
  /// Keep surfaces hidden everywhere, with their intersection lists, in the
  /// grid's voxel lists (a motion can uncover them). Needed by update();
  /// off saves their memory for a single static frame.
  bool keepHiddenSurfaces = true;
  /// Called now and then during a full build (and a ShadowSolution's
  /// backprojections) with the fraction done, 0 to 1. Returning false asks
  /// to stop: the computation then throws OperationCancelled
  /// (scene/SceneError.h). Empty: no reports.
  std::function<bool(double)> progress;
};

struct MesherStats {
  std::array<int, 7> surfacesByType{};  ///< indexed by EventType; cast surfaces with a visible piece
  int surfacesCast = 0;                 ///< all surfaces cast, visible or not
  int contactEdges = 0;
  double secondsEnumerateAndCast = 0.0;
  double secondsInsert = 0.0;
};

class DiscontinuityMesher {
 public:
  DiscontinuityMesher(const Scene& scene, const FrameGeometry& frame, MesherOptions options = {});
  ~DiscontinuityMesher();

  /// Builds every surface and every receiver mesh from scratch.
  void build();

  /// The paper's incremental update (§4) to `next`, a frame of the same
  /// scene in which dynamic objects moved: motion volumes, DS_s and DS_d
  /// from the grid, edges removed in R2d, static surfaces re-swept from
  /// their intersection lists, the moved objects' surfaces cast anew, edges
  /// re-inserted. Faces created or changed are flagged modified in their
  /// ReceiverMesh. Afterwards the meshes equal those of a mesher built from
  /// scratch for `next` (up to surface and face ids).
  UpdateReport update(const FrameGeometry& next);
  const FrameGeometry& frame() const;
  /// Clears every receiver mesh's modified flags (once the caller has
  /// rebuilt the backprojections of the modified faces).
  void clearModifiedFaces();

  /// Every surface ever made, indexed by id; removed ones (an update
  /// replaced them) have `removed` set and no pieces.
  const std::vector<DiscontinuitySurface>& surfaces() const;
  const ReceiverMesh& mesh(int polygonId) const;
  const std::vector<ReceiverMesh>& meshes() const;
  const MesherStats& stats() const;
  const UniformGrid& grid() const;
  const SceneTopology& topology() const;

 private:
  friend class IncrementalUpdate;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
