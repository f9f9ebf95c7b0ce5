#pragma once
// The arrangement typedefs of the receiver mesh, in one place (as CGAL's
// arr_exact_construction_segments.h). Heavy: include only from .cpp files;
// ReceiverMesh.h keeps them behind its PIMPL.

#include <algorithm>
#include <iterator>
#include <unordered_set>
#include <optional>
#include <vector>

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include "geometry/Kernel.h"
#include "mesh/ReceiverMesh.h"

namespace penumbra {
namespace mesh_detail {

/// An edge's sources: sorted and unique, so that equal sets compare equal
/// (CGAL merges two edges only when their data compare equal).
using SourceList = std::vector<EdgeSource>;

/// Overlapping curves get the union of their sources.
struct SourceUnion {
  SourceList operator()(const SourceList& x, const SourceList& y) const {
    SourceList out;
    out.reserve(x.size() + y.size());
    std::set_union(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out));
    return out;
  }
};

using SegmentTraits = CGAL::Arr_segment_traits_2<ExactKernel>;
using Traits = CGAL::Arr_curve_data_traits_2<SegmentTraits, SourceList, SourceUnion>;
using Curve = Traits::Curve_2;
using XCurve = Traits::X_monotone_curve_2;

struct VertexData {
  bool polygonVertex = false;  ///< an outline vertex: never merged away
};
struct HalfedgeData {};
struct FaceData {
  int faceId = -1;  ///< -1: the exterior, or not assigned yet
  int aspectId = -1;
  bool modified = false;
  /// interiorPointOf the face, once asked for (a function of the face's
  /// geometry alone); dropped whenever an edge of the face changes.
  mutable std::optional<ExactPoint2> interiorPoint;
  /// The box of the boundary lifted to world coordinates, once asked for;
  /// dropped with interiorPoint.
  mutable std::optional<Box3> liftedBounds;
  void forgetGeometry() const {
    interiorPoint.reset();
    liftedBounds.reset();
  }
};

/// The extended DCEL, plus the cleanup CGAL 5.5 misses: when remove_edge
/// merges two adjacent bounded faces it deletes the second face but not its
/// outer-CCB record (Arrangement_on_surface_2_impl.h, _remove_edge, case
/// 3.4.1), so every removed edge between two faces left one record behind
/// (the soak's heap grew by ~100 records a frame, issue 8).
class Dcel : public CGAL::Arr_extended_dcel<Traits, VertexData, HalfedgeData, FaceData> {
 public:
  /// Deletes the outer-CCB records no halfedge belongs to; returns how many.
  std::size_t deleteUnusedOuterCcbs() {
    std::unordered_set<const Outer_ccb*> used;
    for (Halfedge& h : this->halfedges)
      if (!h.is_on_inner_ccb()) used.insert(h.outer_ccb());
    std::size_t deleted = 0;
    for (auto it = this->out_ccbs.begin(); it != this->out_ccbs.end();) {
      Outer_ccb* record = &*it++;
      if (used.count(record)) continue;
      this->delete_outer_ccb(record);
      ++deleted;
    }
    return deleted;
  }
};
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;

}  // namespace mesh_detail
}  // namespace penumbra
