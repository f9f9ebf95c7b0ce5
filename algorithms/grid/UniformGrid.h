#pragma once
// The regular grid of paper §3.1: each voxel lists the polygons that cut it
// and the discontinuity surfaces cast through it, so casting a surface and
// finding the events near a moving object both traverse a few voxels instead
// of the scene. Every voxel query is conservative: a voxel whose closed box
// may meet the geometry is included (a miss would lose a shadow, an extra
// voxel only costs time), with a small relative tolerance over double
// arithmetic.

#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

class UniformGrid {
 public:
  /// A grid over `bounds` padded by 1e-3 of its diagonal on every side (so
  /// polygons on the boundary lie inside). Throws std::invalid_argument for
  /// empty or non-finite bounds or a resolution below 1.
  explicit UniformGrid(const Box3& bounds, std::array<int, 3> resolution = {15, 15, 15});
  UniformGrid(const UniformGrid&) = delete;
  UniformGrid& operator=(const UniformGrid&) = delete;
  UniformGrid(UniformGrid&&) = default;
  UniformGrid& operator=(UniformGrid&&) = default;

  /// The padded bounds the voxels tile.
  const Box3& bounds() const { return bounds_; }
  std::array<int, 3> resolution() const { return resolution_; }
  int voxelCount() const { return resolution_[0] * resolution_[1] * resolution_[2]; }
  int voxelIndex(int i, int j, int k) const { return i + resolution_[0] * (j + resolution_[1] * k); }
  std::array<int, 3> voxelCoords(int voxel) const;
  /// The closed box of a voxel; neighbours share their faces exactly.
  Box3 voxelBounds(int voxel) const;
  /// A voxel whose closed box contains `p`, or -1 outside the grid.
  int voxelContaining(const Vec3& p) const;

  /// Lists `id` in every voxel the polygon may cut. Convex polygons are
  /// tested as they are, others triangle by triangle. Re-inserting an id
  /// replaces its old entries.
  void insertPolygon(int id, const std::vector<Vec3>& polygon);
  void removePolygon(int id);
  /// In no particular order once polygons have been removed.
  const std::vector<int>& polygonsInVoxel(int voxel) const { return polygons_[voxel]; }
  /// The voxels `id` was listed in (empty for an unknown id).
  const std::vector<int>& voxelsOfPolygon(int id) const;

  /// Records that surface `surfaceId` crosses `voxel`; a repeat is ignored.
  void addSurface(int voxel, int surfaceId);
  void addSurface(const std::vector<int>& voxels, int surfaceId);
  /// Removes the surface from every voxel it was added to.
  void removeSurface(int surfaceId);
  /// The same for many surfaces: one pass over each voxel list they are in
  /// (removing them one by one searches those lists once per surface).
  void removeSurfaces(const std::vector<int>& surfaceIds);
  /// In no particular order once surfaces have been removed.
  const std::vector<int>& surfacesInVoxel(int voxel) const { return surfaces_[voxel]; }
  /// Ascending.
  const std::vector<int>& voxelsOfSurface(int surfaceId) const;

  /// Visits, in order along the segment from `a` to `b`, each voxel whose
  /// closed box the segment may touch, once. A 3D DDA after Amanatides & Woo
  /// that tracks, per axis, the window of cells whose slightly widened slab
  /// contains the current point instead of a single cell: where the segment
  /// crosses a grid plane, edge or corner (or runs inside a grid plane) the
  /// window holds both sides, so ties never skip a voxel. `visit(int voxel)`
  /// may return bool; false stops the walk. Throws std::invalid_argument for
  /// a non-finite point.
  template <class F>
  void walkSegment(const Vec3& a, const Vec3& b, F&& visit) const;

  /// The voxels (ascending) a planar convex polygon may cut: the voxels of
  /// its bounding box whose column meets the polygon's plane slab, each then
  /// checked by a separating-axis test. For a non-convex polygon the result
  /// covers its convex hull. Throws std::invalid_argument for a non-finite
  /// vertex.
  std::vector<int> voxelsOfConvexPolygon(const std::vector<Vec3>& polygon) const;
  /// The voxels (ascending) whose boxes may meet `box`: its cell range with
  /// one cell of slack each way (a rounded quotient may miss a boundary).
  std::vector<int> voxelsOfBox(const Box3& box) const;
  /// Sorted, deduplicated union of the polygon lists of `voxels`.
  std::vector<int> polygonsNear(const std::vector<int>& voxels) const;
  /// Sorted, deduplicated union of the surface lists of `voxels`.
  std::vector<int> surfacesNear(const std::vector<int>& voxels) const;

  /// Memory held by the lists (voxel lists and their reverse index), for the
  /// storage statistics the paper reports.
  std::size_t polygonListBytes() const;
  /// Kept up to date by addSurface and removeSurfaces: a recount walks every
  /// voxel, a tenth of a second per update in a 10,000-polygon scene.
  std::size_t surfaceListBytes() const { return surfaceListBytes_; }
  /// The same by walking every list (the reference the running count is tested against).
  std::size_t surfaceListBytesRecounted() const;

 private:
  /// Widening of every slab in grid-space tests: relative to the cell size
  /// and to the magnitude of the coordinates involved (`magnitude`).
  double tolerance(int axis, double magnitude) const {
    return 1e-9 * cell_[axis] + 64 * DBL_EPSILON * magnitude;
  }
  /// The cells [first, last] of `axis` whose slab widened by `tol` meets
  /// [lo, hi]; first > last when none does.
  void cellRange(int axis, double lo, double hi, double tol, int& first, int& last) const;
  std::vector<int> voxelsOfPolygonPieces(const std::vector<Vec3>& polygon) const;

  Box3 bounds_;
  std::array<int, 3> resolution_;
  std::array<double, 3> cell_;
  /// Grid plane coordinates per axis, resolution + 1 of them; the last is the
  /// upper bound exactly.
  std::array<std::vector<double>, 3> planes_;
  double magnitude_ = 0;  ///< largest |coordinate| of the bounds
  std::vector<std::vector<int>> polygons_;
  std::vector<std::vector<int>> surfaces_;
  std::unordered_map<int, std::vector<int>> polygonVoxels_;
  std::unordered_map<int, std::vector<int>> surfaceVoxels_;
  std::size_t surfaceListBytes_ = 0;  ///< capacity of surfaces_ and surfaceVoxels_, in bytes
};

template <class F>
void UniformGrid::walkSegment(const Vec3& a, const Vec3& b, F&& visit) const {
  // Per axis, cell c is in the window for t in [enter, leave] (t along
  // a→b); cells are met in travel order k = 0.., and both enter(k) and
  // leave(k) grow with k, so each window is a contiguous run of k that only
  // slides forward. At equal times a cell enters before its neighbour
  // leaves, so at a crossing both are in the window.
  if (!isFinite(a) || !isFinite(b)) throw std::invalid_argument("UniformGrid::walkSegment: non-finite point");
  double magnitude = magnitude_;
  for (int axis = 0; axis < 3; ++axis)
    magnitude = std::fmax(magnitude, std::fmax(std::fabs(a[axis]), std::fabs(b[axis])));
  const Vec3 d = b - a;
  struct Axis {
    int n = 0;
    bool forward = true;
    bool moving = false;
    int first = 0, last = -1;  // window, in travel order
  };
  std::array<Axis, 3> axes;
  std::array<double, 3> tol;
  for (int axis = 0; axis < 3; ++axis) {
    Axis& ax = axes[axis];
    ax.n = resolution_[axis];
    ax.forward = d[axis] >= 0;
    ax.moving = d[axis] != 0;
    tol[axis] = tolerance(axis, magnitude);
  }
  auto cellOf = [&](int axis, int k) { return axes[axis].forward ? k : axes[axis].n - 1 - k; };
  auto enterTime = [&](int axis, int k) {
    const int c = cellOf(axis, k);
    const double bound = axes[axis].forward ? planes_[axis][c] - tol[axis] : planes_[axis][c + 1] + tol[axis];
    return (bound - a[axis]) / d[axis];
  };
  auto leaveTime = [&](int axis, int k) {
    const int c = cellOf(axis, k);
    const double bound = axes[axis].forward ? planes_[axis][c + 1] + tol[axis] : planes_[axis][c] - tol[axis];
    return (bound - a[axis]) / d[axis];
  };
  for (int axis = 0; axis < 3; ++axis) {
    Axis& ax = axes[axis];
    if (!ax.moving) {
      cellRange(axis, a[axis], a[axis], tol[axis], ax.first, ax.last);  // travel order = cell order
      if (ax.first > ax.last) return;  // parallel to this axis and outside the grid
      continue;
    }
    ax.first = 0;
    while (ax.first < ax.n && leaveTime(axis, ax.first) < 0) ++ax.first;
    ax.last = ax.first - 1;
    while (ax.last + 1 < ax.n && enterTime(axis, ax.last + 1) <= 0) ++ax.last;
  }

  // Returns false when the visitor asked to stop.
  auto emit = [&](int voxel) {
    if constexpr (std::is_same_v<std::invoke_result_t<F&, int>, bool>) {
      return static_cast<bool>(visit(voxel));
    } else {
      visit(voxel);
      return true;
    }
  };
  // Visits the voxels with travel index `fixedK` on `fixedAxis` (none fixed: -1)
  // and the other axes in their windows.
  auto emitBlock = [&](int fixedAxis, int fixedK) {
    std::array<int, 3> lo, hi;
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = axis == fixedAxis ? fixedK : axes[axis].first;
      hi[axis] = axis == fixedAxis ? fixedK : axes[axis].last;
      if (lo[axis] > hi[axis]) return true;
    }
    for (int kz = lo[2]; kz <= hi[2]; ++kz)
      for (int ky = lo[1]; ky <= hi[1]; ++ky)
        for (int kx = lo[0]; kx <= hi[0]; ++kx)
          if (!emit(voxelIndex(cellOf(0, kx), cellOf(1, ky), cellOf(2, kz)))) return false;
    return true;
  };
  if (!emitBlock(-1, 0)) return;

  while (true) {
    int next = -1;
    double nextTime = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const Axis& ax = axes[axis];
      if (!ax.moving || ax.last + 1 >= ax.n) continue;
      const double t = enterTime(axis, ax.last + 1);
      if (t <= 1 && (next < 0 || t < nextTime)) { next = axis; nextTime = t; }
    }
    if (next < 0) return;
    // Cells that left strictly before this entry are gone by then.
    for (int axis = 0; axis < 3; ++axis) {
      Axis& ax = axes[axis];
      if (!ax.moving) continue;
      while (ax.first <= ax.last && leaveTime(axis, ax.first) < nextTime) ++ax.first;
      if (ax.first > ax.last && ax.last + 1 >= ax.n) return;  // left the grid for good
    }
    Axis& ax = axes[next];
    ++ax.last;
    if (!emitBlock(next, ax.last)) return;
  }
}

}  // namespace penumbra
