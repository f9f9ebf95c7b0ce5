#pragma once
// Backprojections carried across a receiver's mesh by the events on its
// edges (Drettakis & Fiume 1994): per light, a face whose edge to a solved
// neighbour carries no event of that light has the neighbour's
// backprojection, moved to the face's own point (the labelled loops rebuilt
// there: nothing is clipped). Across edges with an event of the light the
// backprojection is the whole reference clipping at the face's point.
//
// Why not clip less across an event? Re-clipping only the occluders that
// hide part of the light from the neighbour plus the event's generators is
// not sound: an occluder can come to hide part of the light with no visual
// event at all: where the light's corner passes behind the edge between two
// front faces of a nearer box, the box's other front face takes over hiding
// it, unseen by any event (the two-box scene of DiscontinuityMesherTest has
// such a face; that re-clipping got it wrong, 0.04 % of the maximum). Drettakis
// and Fiume avoid that by editing the backprojection's structure by the
// event's type instead of re-clipping; that structural edit is not written
// here (docs/discontinuity-mesh.md).
//
// Sound where the mesh is complete (a face's aspect is constant, and an edge
// without an event of a light leaves that light's aspect unchanged); the
// tests compare every face with the whole clipping. MesherOptions::
// backprojection = Seed clips every face.

#include <functional>
#include <vector>

#include "irradiance/ReferenceIrradiance.h"
#include "mesh/ReceiverMesh.h"
#include "scene/Scene.h"

namespace penumbra {

struct SolvedFace {
  int polygonId = -1;
  int faceId = -1;                     ///< the receiver mesh's own face id
  std::vector<VisibleRegion> aspects;  ///< one per light
};

/// How backprojections were obtained, counted per face and light.
struct BackprojectionCounts {
  int clipped = 0;  ///< the whole reference clipping (a seed, or across an event of the light)
  int carried = 0;  ///< from a neighbour: no event of the light between them

  BackprojectionCounts& operator+=(const BackprojectionCounts& o);
};

class BackprojectionPropagation {
 public:
  /// Both references must outlive the object.
  BackprojectionPropagation(const Scene& scene, const FrameGeometry& frame, const ReferenceIrradiance& reference);

  /// The face's backprojections by the whole clipping at its interior point;
  /// empty for the lights `solveLight` says no to.
  SolvedFace seed(const ReceiverMesh& mesh, const MeshFace& face, const std::vector<bool>& solveLight,
                  BackprojectionCounts& counts) const;

  /// Backprojections of the faces of `mesh` whose ids are in `wanted`, in
  /// that order. `faces` are the mesh's faces with interior points; `known`
  /// gives the valid backprojection of another face of the mesh (null when
  /// there is none), where an update starts from. `solveLight`: as for seed().
  std::vector<SolvedFace> propagate(const ReceiverMesh& mesh, const std::vector<MeshFace>& faces,
                                    const std::vector<int>& wanted,
                                    const std::function<const SolvedFace*(int faceId)>& known,
                                    const std::vector<bool>& solveLight, BackprojectionCounts& counts) const;

 private:
  const Scene& scene_;
  const FrameGeometry& frame_;
  const ReferenceIrradiance& reference_;
};

}  // namespace penumbra
