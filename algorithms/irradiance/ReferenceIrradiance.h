#pragma once
// The slow exact oracle (issue 2): for a point on a receiver, the exact
// visible part of each light by clipping every occluder, as a labelled region
// (the backprojection "aspect"), and its irradiance by Lambert's formula.
// Never approximates; culls only what provably cannot occlude.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geometry/Vec3.h"
#include "scene/Scene.h"

namespace penumbra {

/// What generates a vertex of the visible region of a light.
struct RegionVertexLabel {
  enum class Kind {
    LightVertex,         ///< a vertex of the light (a = its index)
    HorizonVertex,       ///< a light edge (a) cut by the receiver's plane
    LightEdgeOccluderEdge,  ///< light edge a ∩ plane(p, occluder edge e)
    HorizonOccluderEdge, ///< the horizon line ∩ plane(p, occluder edge e)
    OccluderVertex,      ///< the projection of occluder vertex v
    OccluderEdgeCrossing ///< projections of occluder edges e and f cross
  };
  Kind kind = Kind::LightVertex;
  int a = -1;            ///< light vertex or edge index
  /// Occluder features are named by world coordinates of their endpoints, so
  /// that edges shared by adjacent polygons name one feature (welding).
  std::vector<Vec3> features;

  bool operator==(const RegionVertexLabel& o) const;
  bool operator<(const RegionVertexLabel& o) const;
  std::string toString() const;
};

struct RegionLoop {
  std::vector<Vec3> vertices;  ///< on the light plane, world coordinates
  std::vector<RegionVertexLabel> labels;
  bool hole = false;           ///< traversed clockwise seen from the lit side
};

/// One loop's cyclic label sequence, canonically rotated ("outer:" or
/// "hole:" first): what aspectKey() is made of.
std::string loopKey(const RegionLoop& loop);

/// The visible part of one light from one point.
struct VisibleRegion {
  int lightIndex = 0;
  std::vector<RegionLoop> loops;
  double irradiance = 0.0;  ///< radiance × Lambert factor, W·m⁻²

  /// The labelled structure: loops as cyclic label sequences, canonically
  /// rotated and sorted. Equal aspects mean the same backprojection topology.
  std::string aspectKey() const;
};

class ReferenceIrradiance {
 public:
  ReferenceIrradiance(const Scene& scene, const FrameGeometry& frame);
  ~ReferenceIrradiance();
  ReferenceIrradiance(const ReferenceIrradiance&) = delete;
  ReferenceIrradiance& operator=(const ReferenceIrradiance&) = delete;

  /// Exact visible region of light `lightIndex` from point p on the front of
  /// polygon `receiverId`.
  VisibleRegion visibleRegion(const Vec3& p, int receiverId, int lightIndex) const;

  /// The same, with only the polygons of `objects` (sorted object indices)
  /// clipped, keeping of the parts of the light they leave visible those
  /// that have a loop `known` names (by loopKey) and those no polygon of
  /// another object hides (tested along the segment from p to one point
  /// inside the part). The clipping's cost follows the polygons of
  /// `objects`, not the scene's. It equals visibleRegion() when every other
  /// object either hides a whole part or none of it and the parts that none
  /// hides are known (meshing/BackprojectionPropagation.h says when).
  VisibleRegion visibleRegionAmong(const Vec3& p, int receiverId, int lightIndex, const std::vector<int>& objects,
                                   const std::function<bool(const std::string& loopKey)>& known,
                                   int& hiddenParts) const;

  /// Sum over all lights of the exact irradiance at p on polygon receiverId.
  double irradiance(const Vec3& p, int receiverId) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
