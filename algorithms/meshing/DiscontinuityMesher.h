#pragma once
// The complete discontinuity mesh of one frame, from scratch (paper §2.2,
// §3.1, §3.3): the scene's polygons in the regular grid, every discontinuity
// surface of every light enumerated with its tangency tests, cast through the
// grid with 2D visibility, and the visible pieces inserted into each
// receiver's planar mesh with their provenance.
//
// Not done yet (stated, not hidden): EEE surfaces; non-emitter EV; events of
// the horizon line where a receiver's plane cuts a light. Faces whose aspect
// depends on those are merged with a neighbour in the mesh.

#include <array>
#include <memory>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "events/PencilCasting.h"
#include "grid/UniformGrid.h"
#include "mesh/ReceiverMesh.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

struct MesherOptions {
  /// Voxels per axis of the regular grid (the paper uses 15×15×15).
  std::array<int, 3> gridResolution{15, 15, 15};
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

  const std::vector<DiscontinuitySurface>& surfaces() const;
  const ReceiverMesh& mesh(int polygonId) const;
  const std::vector<ReceiverMesh>& meshes() const;
  const MesherStats& stats() const;
  const UniformGrid& grid() const;
  const SceneTopology& topology() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
