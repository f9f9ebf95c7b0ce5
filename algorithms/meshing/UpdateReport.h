#pragma once
// What one incremental update (paper §4) did: which objects moved, the
// motion volume(s) per light, the modified regions R2d per receiver, what
// was removed, re-swept and re-inserted, and where the time went. Filled by
// DiscontinuityMesher::update and ShadowSolution::update; read by the batch
// stats, the VTK filters' debug outputs and the app.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

/// The volume of space whose discontinuities a motion can change, for one
/// light (paper §3.2): every line from the light through the moving
/// object(s) at the old or the new pose lies inside it. Kept as a convex
/// polyhedron (outward half-spaces n·x <= d) and its boundary triangles for
/// display.
struct MotionVolume {
  int lightId = -1;
  /// 0: the union of old and new pose (one hull); 1 / 2: the old / new pose
  /// when the two are kept separate (they overlap little, paper §6).
  int part = 0;
  std::vector<Vec3> planeNormals;
  std::vector<double> planeOffsets;
  std::vector<std::array<Vec3, 3>> boundary;
  double volume = 0.0;  ///< m³

  /// Whether p is inside or on the volume (the half-spaces widened by `margin`).
  bool contains(const Vec3& p, double margin = 0.0) const {
    for (std::size_t i = 0; i < planeNormals.size(); ++i)
      if (dot(planeNormals[i], p) > planeOffsets[i] + margin) return false;
    return true;
  }
};

/// R2d: the part of one receiver polygon inside a motion volume, as a convex
/// polygon in world coordinates (the receiver's triangles clipped, merged).
struct ModifiedRegion {
  int polygonId = -1;
  int lightId = -1;
  std::vector<std::vector<Vec3>> pieces;  ///< convex pieces (one per receiver triangle cut)
};

struct UpdateReport {
  /// False when the update recomputed everything (first frame, a moving
  /// light, a changed scene); the reason then says why.
  bool incremental = false;
  std::string reason;
  std::vector<int> movedObjects;
  /// Per light: "none" (the motion does not reach the light's view),
  /// "union" or "separate".
  std::vector<std::string> volumeKind;
  std::vector<MotionVolume> motionVolumes;
  std::vector<ModifiedRegion> modifiedRegions;

  // Counts.
  int dynamicSurfacesRemoved = 0;   ///< DS_d of the old pose
  int dynamicSurfacesAdded = 0;     ///< surfaces of the new pose with a generator on a moved object
  int staticSurfacesConsidered = 0; ///< DS_s: static surfaces listed in the volume's voxels
  int staticSurfacesResswept = 0;   ///< their lists met the moving object: visibility re-swept
  int staticSurfacesChanged = 0;    ///< whose visible pieces changed
  int dynamicEdgesDeleted = 0;      ///< dynEdgeDelList
  int staticEdgesDeleted = 0;       ///< statEdgeDelList
  int segmentsInserted = 0;
  int receiversTouched = 0;
  int facesModified = 0;            ///< created or changed by the edits
  int facesReevaluated = 0;         ///< backprojections rebuilt (modified, or inside a volume)
  int facesTotal = 0;
  /// Pieces removed or inserted outside every motion volume (off the moved
  /// polygons): 0 when the volume bounds the change, as it must.
  int piecesOutsideVolume = 0;
  /// Receivers whose mesh changed, and those rebuilt whole (the moved
  /// polygons: their meshes live in their own moving plane), ascending.
  std::vector<int> editedReceivers;
  std::vector<int> rebuiltReceivers;

  // Memory of the incremental structures after the update.
  std::size_t intersectionListBytes = 0;
  std::size_t voxelSurfaceListBytes = 0;

  // Seconds per step.
  double secondsMotionVolume = 0.0;        ///< poses, topology, grid, motion volumes
  double secondsFindChanged = 0.0;         ///< findChangedSpaceAndDS
  double secondsProcessEdges = 0.0;        ///< processModifiedEdges
  double secondsStaticVisibility = 0.0;    ///< re-intersect + re-sweep static surfaces
  double secondsDynamicSurfaces = 0.0;     ///< cast the moved objects' surfaces (incl. checkForEEE)
  double secondsCleanupAndInsert = 0.0;    ///< edge removal and re-insertion
  double secondsBackprojection = 0.0;      ///< modified faces only
  double secondsTotal = 0.0;
};

}  // namespace penumbra
