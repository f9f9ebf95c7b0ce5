#pragma once
// The complete discontinuity mesh of one frame, from scratch (paper §2.2,
// §3.1, §3.3): the scene's polygons in the regular grid, every discontinuity
// surface of every light enumerated with its tangency tests, cast through the
// grid with 2D visibility, and the visible pieces inserted into each
// receiver's planar mesh with their provenance.
//
// Families: EV with the vertex on the light, EV with the edge on the light,
// non-emitter EV, EEE with a light edge (general, and degenerate to a pencil
// in an occluder face's plane, per corner triangle for faces planar only to
// within rounding), EEE with three occluder edges (type 5, from exact EEV
// lines and sampled EEEE lines), pencils through the point where edges of
// two objects cross, horizon events (a receiver's plane cutting a light),
// contact D0 edges, and the lines where a polygon passes through a receiver
// (inserted as contacts).
// Not complete everywhere (docs/discontinuity-mesh.md): the default scene is
// complete by three probes per face, denser probing still finds faces with
// two aspects (EEE curves that stop short, islands narrower than a sample
// step, degenerate EEE with two parallel edges).
// EEE visibility ends are bisected to the chord tolerance, not exact.

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "analysis/SceneAnalysis.h"
#include "events/DiscontinuitySurface.h"
#include "events/PencilCasting.h"
#include "grid/UniformGrid.h"
#include "meshing/UpdateReport.h"
#include "mesh/ReceiverMesh.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

/// How ShadowSolution gives each face its backprojection.
enum class BackprojectionMethod {
  /// Seed one face, propagate across the mesh by the events on its edges
  /// (meshing/BackprojectionPropagation.h): carried across edges without an
  /// event of the light, edited by the event across one (meshing/
  /// AspectEdit.h), clipped whole where the edit does not apply. The cost
  /// per face follows the occluders around the face, not the scene.
  Propagate,
  /// As Propagate without the edits: the whole clipping across every event
  /// (what sessions before 12 did; kept to measure the edits against).
  Clip,
  /// As Clip, but across an event of a light the clipping only of the
  /// objects labelling the neighbour's backprojection and generating the
  /// edge's events (BackprojectionPropagation.h). Equal to Propagate where
  /// every edge carries all its events, which the tests use it to check; not
  /// faster (nearly every occluder in a face's shaft labels its region).
  Reclip,
  /// The whole reference clipping at every face's interior point: the slow
  /// path, independent of the mesh's completeness (used for checks, and for
  /// boundariesOnly, whose faces are not complete).
  Seed,
};

struct MesherOptions {
  /// Voxels per axis of the regular grid (the paper uses 15×15×15).
  std::array<int, 3> gridResolution{15, 15, 15};
  /// Keep surfaces hidden everywhere, with their intersection lists, in the
  /// grid's voxel lists (a motion can uncover them). Needed by update();
  /// off saves their memory for a single static frame.
  bool keepHiddenSurfaces = true;
  /// The incremental structures (intersection lists stored with the
  /// surfaces, the grid's voxel surface lists, hidden surfaces, pencil
  /// frontiers) are built only when the scene has a dynamic object or this
  /// is set (interactive editing moves objects the file does not: the app
  /// sets it). Without them update() recomputes a moved frame from scratch.
  bool keepForEditing = false;
  /// Without incremental structures, EV and pencil-shaped EEE surfaces may
  /// be first cast against the blockers within this fraction of the grid's
  /// diagonal of their generators, then four times as far while what their
  /// lines reach leaves that (the same pieces; DiscontinuityMesher::Impl::
  /// cast). 0 (the default): every cast takes the blockers to the scene's
  /// end. Measured on clutter-1000, -2000 and -10000, 1/16 was slower (a
  /// quarter of the casts widened and cast twice, while most of a fan's cuts
  /// lie near its generators anyway): off until a scene shows a gain.
  double firstCastReach = 0.0;
  /// Interior vertices of curved EEE traces at doubles computed from the
  /// generators (EeeCastOptions::roundCurvedVertices). Default: on (a
  /// third less casting and half the insertion of EEE-rich scenes, a sixth
  /// less memory; docs/discontinuity-mesh.md, "Session 21").
  bool roundCurvedEeeVertices = true;
  /// Backprojections of the faces (ShadowSolution). Default: Propagate.
  BackprojectionMethod backprojection = BackprojectionMethod::Propagate;

  // --- Asking for less (issue 9). The default is the complete exact result. ---
  /// Skip what the scene analysis (analysis/SceneAnalysis.h) proves empty:
  /// unseen receivers, unoccluded receivers' shadow work, polygons that
  /// shadow no asked-for receiver. Off casts everything; the mesh edges on
  /// every receiver some light sees and all irradiance are the same (tested),
  /// unseen receivers then may carry contact and light-plane edges.
  bool sceneAnalysis = true;
  /// Lights to compute (indices into Scene::lights); empty: all. The others
  /// cast nothing and add nothing to the irradiance.
  std::vector<int> lights;
  /// Receivers to mesh and light (PolygonIds); empty: all. The others keep
  /// their boundary only and irradiance 0 (not computed); every polygon
  /// still occludes.
  std::vector<int> receivers;
  /// A quick preview: only the maximal umbra and penumbra boundaries (EV
  /// surfaces whose plane supports both the light and the occluder), the
  /// light-plane traces and the contacts; no non-emitter EV, EEE, face-plane
  /// or horizon surfaces. Faces are then not complete: irradiance inside a
  /// penumbra is that face's seed backprojection rebuilt, not exact.
  bool boundariesOnly = false;
  /// Called now and then during a full build (and a ShadowSolution's
  /// backprojections) with the fraction done, 0 to 1. Returning false asks
  /// to stop: the computation then throws OperationCancelled
  /// (scene/SceneError.h). Empty: no reports.
  std::function<bool(double)> progress;
};

/// Work the scene analysis and the options left out, by reason (issue 9).
/// The counts are of a full build (an update does not add to them).
struct SkipCounts {
  int lightsNotAsked = 0;
  int featuresOfSilentPolygons = 0;  ///< generators on a polygon that shadows no asked-for receiver: not cast
  int horizonSearchesSkipped = 0;    ///< (light, receiver) cut by the light: unoccluded, unseen by every light, or not asked
  int lightPlaneTracesSkipped = 0;   ///< (light, receiver) pairs: receiver unseen by every light, or not asked
  int contactReceiversSkipped = 0;   ///< receivers no asked-for light sees, or not asked
  int piecesOnReceiversNotAsked = 0; ///< visible pieces dropped: their receiver is not asked for
  int evNotExtremal = 0;             ///< boundaries only: EV surfaces not on an umbra/penumbra boundary
  int familiesNotEnumerated = 0;     ///< boundaries only: (light, family) enumerations left out
  // Tests the mesher always made (now counted): candidates against the exact test's survivors.
  int nonEmitterPairsConsidered = 0; ///< (vertex, edge) candidates from the grid
  int nonEmitterPairsWithLine = 0;   ///< of which share a line through the light (exact)
  int eeeKeysConsidered = 0;         ///< (light edge, edge, edge) candidates
  int eeeKeysWithLine = 0;           ///< of which a valid line meets all three over some interval (exact)
};

struct MesherStats {
  std::array<int, 7> surfacesByType{};  ///< indexed by EventType; cast surfaces with a visible piece
  int surfacesCast = 0;                 ///< all surfaces cast, visible or not
  int castsShort = 0;                   ///< pencil casts final short of the scene's end (MesherOptions::firstCastReach)
  int castsWidened = 0;                 ///< truncated pencil casts done again wider
  int contactEdges = 0;
  double secondsEnumerateAndCast = 0.0;
  double secondsInsert = 0.0;
  double secondsAnalysis = 0.0;
  SkipCounts skips;
  bool incrementalStructures = true;    ///< built (see MesherOptions::keepForEditing)
  std::size_t intersectionListBytes = 0;
  std::size_t voxelSurfaceListBytes = 0;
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
  /// What the current frame calls for (the analysis of the last build or update).
  const SceneAnalysis& analysis() const;

 private:
  friend class IncrementalUpdate;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
