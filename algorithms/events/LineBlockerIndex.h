#pragma once
// A small uniform grid over one family's blockers, so that each sampled
// line of an EEE surface tests the triangles near it instead of every
// triangle in the family's box (thousands in a cluttered scene, most far
// from any one line). Doubles with a padding far above the rounding of the
// double line and corners: it may name a triangle the line misses, never
// leave out one it meets; the exact test decides.

#include <vector>

#include "events/PencilCasting.h"

namespace penumbra {

class LineBlockerIndex {
 public:
  explicit LineBlockerIndex(const std::vector<const ExactTriangle*>& triangles);

  /// The positions in the constructor's list of every triangle the ray
  /// origin + s·direction, s ≥ 0, may meet; each once, in no set order.
  void candidates(const Vec3& origin, const Vec3& direction, std::vector<int>& out) const;

  int cellCount() const { return count_[0] * count_[1] * count_[2]; }

 private:
  int cellOf(int axis, double x) const;

  Box3 box_;  ///< the triangles' box, padded
  double pad_ = 0.0;
  int count_[3] = {1, 1, 1};
  double cell_[3] = {1, 1, 1};
  /// The cells' triangles, cell after cell (cell c: cellStart_[c] to
  /// cellStart_[c + 1]): one array, no allocation per cell.
  std::vector<int> cellStart_, cellTriangles_;
  mutable std::vector<unsigned> seen_;  ///< per triangle: the query that last named it
  mutable unsigned query_ = 0;
};

}  // namespace penumbra
