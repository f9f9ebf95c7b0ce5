#pragma once
// Backprojections carried across a receiver's mesh by the events on its
// edges (Drettakis & Fiume 1994). Per light, a face whose edges to a solved
// neighbour carry no event of that light has the neighbour's backprojection,
// moved to the face's own point (the labelled loops rebuilt there: nothing
// is clipped). Across edges holding one event of the light (or the
// coincident EV surfaces of an occluder edge parallel to a light edge, one
// strip event), the neighbour's backprojection is edited by that event
// (meshing/AspectEdit.h: the default); where the edit refuses (contacts,
// other coincident events, degenerate pictures, something else in the
// changed region) and with
// MesherOptions::backprojection = Clip, the whole reference clipping at the
// face's point. A face all of whose solved neighbours refuse waits until
// another neighbour is solved (it may carry or edit from that one); only
// when every face left waits is one clipped (office-145: 727 -> 697 of 999
// faces clipped, 145 of them seeds). Faces meeting along several edges
// differ by what crossing any one of them changes: each edge's events are
// tried alone, then all together.
//
// Reclipping does not wait: it is a check of the edges it crosses, and
// waiting makes it cross others. There it finds two hard cases wrong
// (session 15; the default propagation is right on both): in frame 1 of
// coincident-boxes-nudged one floor face (0.0190 against 0.0294; not yet
// explained: a reclipping assumption fails there), and in frame 1 of
// turned-slab-over-leaning-quad four faces narrower than a double whose
// interior point rounds across the quad's jump (the faces the reference
// comparison of the hard cases leaves out).
//
// Reclipping (MesherOptions::backprojection = Reclip): across an event only
// the objects that can change the region are clipped again, those whose
// features label the neighbour's backprojection and those generating the
// events on the edges between them (S). Why that is enough where every edge
// carries all its events: an object outside S contributes no boundary to
// the neighbour's visible region, and it can start to only at a visual event
// involving it, which would be on the edge (its object in S). So each part
// of the light that S leaves visible is either hidden whole by the other
// objects or not touched by them. Parts with a loop the neighbour has are
// visible (nothing changed them); a part the neighbour lacks is tested along
// one segment from the face's point to a point inside it against the
// polygons outside S. Whole objects, not the polygons labels name: where the
// light's corner passes behind the edge between two front faces of a nearer
// box, the other front face takes over hiding it with no visual event (the
// two-box scene of DiscontinuityMesherTest; clipping the named polygons got
// it wrong by 0.04 % of the maximum). Contacts and traces of the light's
// plane change everything at once: across those it clips whole too, and
// where a label names no feature to find its object by (the boundary of a
// polygon cut by the light's plane, clipped there).
//
// Why it is not the default: it is not faster (session 10, office-145: 2.26
// against 2.36 ms per face; clutter-2000: 3.76 against 3.19), since nearly
// every occluder in a face's shaft bounds its visible region; the cost is the
// exact clipping of those few, not the culling of the rest. And where an edge
// lacks a surface it should carry (two events on one curve, one of them not
// cast) it gives a wrong value where the whole clipping does not. That makes
// it a check: a face whose reclipped backprojection differs from the whole
// clipping names an edge that lacks an event (it found the face-plane events
// of crossing edges, castFacePlaneCrossings). Reclip makes no edits.
//
// Sound where the mesh is complete (a face's aspect is constant; an edge
// without an event of a light leaves that light's aspect unchanged); the
// tests compare every face with the whole clipping. MesherOptions::
// backprojection = Seed clips every face whole.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "irradiance/ReferenceIrradiance.h"
#include "mesh/ReceiverMesh.h"
#include "meshing/AspectEdit.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

struct SolvedFace {
  int polygonId = -1;
  int faceId = -1;                     ///< the receiver mesh's own face id
  std::vector<VisibleRegion> aspects;  ///< one per light
  /// Unique to this backprojection in the process (ShadowSolution stamps
  /// every face it solves): who keeps results derived from it (the
  /// LightingCache) knows by it whether the face was solved again.
  std::uint64_t serial = 0;
};

/// How backprojections were obtained, counted per face and light.
struct BackprojectionCounts {
  int clipped = 0;    ///< the whole reference clipping (a seed)
  int carried = 0;    ///< from a neighbour: no event of the light between them
  int edited = 0;     ///< across one event (or strip): the neighbour's edited by it (AspectEdit.h)
  int editedStrips = 0;  ///< of those, across strip events
  /// Edits tried and refused, by AspectEditRefusal (index 0 unused).
  std::array<int, 7> editRefused{};
  int reclipped = 0;  ///< across an event: the neighbour's and the event's objects clipped
  int hiddenParts = 0;  ///< parts of a light those left visible that another object hides whole
  /// Where the time went (seconds): whole clippings (seeds and faces no
  /// neighbour gave), carrying, and edits (refused ones included).
  double secondsClipping = 0, secondsCarrying = 0, secondsEditing = 0;

  BackprojectionCounts& operator+=(const BackprojectionCounts& o);
};

class BackprojectionPropagation {
 public:
  /// The references must outlive the object; `surfaces` are the mesher's
  /// (an edge's sources name them by index).
  BackprojectionPropagation(const Scene& scene, const FrameGeometry& frame, const SceneTopology& topology,
                            const ReferenceIrradiance& reference, const std::vector<DiscontinuitySurface>& surfaces,
                            bool editAcrossEvents = true, bool reclipAcrossEvents = false);

  /// The face's backprojections by the whole clipping at its interior point;
  /// empty for the lights `solveLight` says no to.
  SolvedFace seed(const ReceiverMesh& mesh, const MeshFace& face, const std::vector<bool>& solveLight,
                  BackprojectionCounts& counts) const;

  /// Backprojections of the faces of `mesh` whose ids are in `wanted`, in
  /// that order. `faces`: at least those and their neighbours, with interior
  /// points (ReceiverMesh::faces with an id set); `known`
  /// gives the valid backprojection of another face of the mesh (null when
  /// there is none), where an update starts from. `solveLight`: as for seed().
  std::vector<SolvedFace> propagate(const ReceiverMesh& mesh, const std::vector<MeshFace>& faces,
                                    const std::vector<int>& wanted,
                                    const std::function<const SolvedFace*(int faceId)>& known,
                                    const std::vector<bool>& solveLight, BackprojectionCounts& counts) const;

 private:
  const Scene& scene_;
  const FrameGeometry& frame_;
  const SceneTopology& topology_;
  const ReferenceIrradiance& reference_;
  const std::vector<DiscontinuitySurface>& surfaces_;
  bool editAcrossEvents_;
  bool reclipAcrossEvents_;
  std::unique_ptr<AspectEditContext> editContext_;
  /// Occluder vertex → the objects having it (labels name features by position).
  std::map<Vec3, std::vector<int>> objectsAt_;

  /// Whether crossing an edge with these sources changes what a light sees
  /// only around the events' generators: not across a contact (inside the
  /// footprint of an object resting on the receiver nothing is seen, so
  /// nothing tells which other objects shade the outside) nor a trace of a
  /// light's plane (behind the light nothing is seen).
  bool changesLocally(const std::vector<EdgeSource>& sources) const;
  /// S for a face across `edges` from a neighbour with backprojection
  /// `aspect`; nothing when a label names no feature to find an object by.
  std::optional<std::vector<int>> objectsToReclip(const VisibleRegion& aspect,
                                                  const std::vector<const MeshEdge*>& edges) const;
};

}  // namespace penumbra
