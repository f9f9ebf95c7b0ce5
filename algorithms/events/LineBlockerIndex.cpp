#include "events/LineBlockerIndex.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace penumbra {

LineBlockerIndex::LineBlockerIndex(const std::vector<const ExactTriangle*>& triangles) : seen_(triangles.size(), 0) {
  for (const ExactTriangle* t : triangles) {
    box_.add(t->da);
    box_.add(t->db);
    box_.add(t->dc);
  }
  if (box_.empty()) return;
  const double diagonal = box_.diagonal();
  pad_ = 1e-7 * std::fmax(diagonal, 1e-300) + 64 * std::numeric_limits<double>::epsilon() *
                                                   std::fmax(maxAbs(box_.lo), maxAbs(box_.hi));
  for (int axis = 0; axis < 3; ++axis) {
    box_.lo[axis] -= pad_;
    box_.hi[axis] += pad_;
  }
  // About two triangles a cell, at most 32 cells an axis.
  double volume = 1.0;
  const double floor = 1e-3 * std::fmax(diagonal, 1e-300);
  for (int axis = 0; axis < 3; ++axis) volume *= std::fmax(box_.hi[axis] - box_.lo[axis], floor);
  const double side = std::cbrt(2.0 * volume / static_cast<double>(std::max<std::size_t>(triangles.size(), 1)));
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = box_.hi[axis] - box_.lo[axis];
    count_[axis] = std::clamp(static_cast<int>(extent / side), 1, 32);
    cell_[axis] = extent / count_[axis];
  }
  // Two passes over the triangles' cell ranges: count, then place.
  std::vector<std::array<int, 6>> ranges(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const ExactTriangle& t = *triangles[i];
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = std::fmin(t.da[axis], std::fmin(t.db[axis], t.dc[axis]));
      const double hi = std::fmax(t.da[axis], std::fmax(t.db[axis], t.dc[axis]));
      ranges[i][axis] = cellOf(axis, lo - pad_);
      ranges[i][axis + 3] = cellOf(axis, hi + pad_);
    }
  }
  cellStart_.assign(static_cast<std::size_t>(cellCount()) + 1, 0);
  auto forEachCell = [&](const std::array<int, 6>& r, auto&& f) {
    for (int k = r[2]; k <= r[5]; ++k)
      for (int j = r[1]; j <= r[4]; ++j)
        for (int m = r[0]; m <= r[3]; ++m) f(static_cast<std::size_t>((k * count_[1] + j) * count_[0] + m));
  };
  for (const auto& r : ranges) forEachCell(r, [&](std::size_t c) { ++cellStart_[c + 1]; });
  for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  cellTriangles_.resize(static_cast<std::size_t>(cellStart_.back()));
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < ranges.size(); ++i)
    forEachCell(ranges[i], [&](std::size_t c) { cellTriangles_[static_cast<std::size_t>(fill[c]++)] = static_cast<int>(i); });
}

int LineBlockerIndex::cellOf(int axis, double x) const {
  const double u = (x - box_.lo[axis]) / cell_[axis];
  if (!(u > 0)) return 0;  // NaN too
  return std::min(count_[axis] - 1, static_cast<int>(u));
}

void LineBlockerIndex::candidates(const Vec3& origin, const Vec3& direction, std::vector<int>& out) const {
  out.clear();
  if (cellTriangles_.empty()) return;
  if (++query_ == 0) {  // wrapped: forget every mark
    std::fill(seen_.begin(), seen_.end(), 0u);
    query_ = 1;
  }
  auto take = [&](int m, int j, int k) {
    const std::size_t c = static_cast<std::size_t>((k * count_[1] + j) * count_[0] + m);
    for (int n = cellStart_[c]; n < cellStart_[c + 1]; ++n)
      if (const int i = cellTriangles_[static_cast<std::size_t>(n)]; seen_[static_cast<std::size_t>(i)] != query_) {
        seen_[static_cast<std::size_t>(i)] = query_;
        out.push_back(i);
      }
  };
  int main = 0;  // the axis the ray moves fastest along
  for (int axis = 1; axis < 3; ++axis)
    if (std::fabs(direction[axis]) > std::fabs(direction[main])) main = axis;
  const double dm = direction[main];
  if (!(std::fabs(dm) > 0) || !isFinite(origin) || !isFinite(direction)) {  // no ray to walk: all of them
    for (int k = 0; k < count_[2]; ++k)
      for (int j = 0; j < count_[1]; ++j)
        for (int m = 0; m < count_[0]; ++m) take(m, j, k);
    return;
  }
  // The ray's part inside the padded box: s in [s0, s1].
  double s0 = 0.0, s1 = HUGE_VAL;
  for (int axis = 0; axis < 3; ++axis) {
    const double o = origin[axis], d = direction[axis];
    if (d == 0) {
      if (o < box_.lo[axis] || o > box_.hi[axis]) return;
      continue;
    }
    double a = (box_.lo[axis] - o) / d, b = (box_.hi[axis] - o) / d;
    if (a > b) std::swap(a, b);
    s0 = std::fmax(s0, a);
    s1 = std::fmin(s1, b);
  }
  if (!(s0 <= s1)) return;
  // Slab by slab along the main axis; in each slab the other two
  // coordinates span the ray's values at the slab's faces, each range
  // widened by the padding (and the faces' s by the padding's worth of s).
  const double slack = pad_ / std::fabs(dm);
  const int first = cellOf(main, origin[main] + s0 * dm), last = cellOf(main, origin[main] + s1 * dm);
  for (int c = std::min(first, last); c <= std::max(first, last); ++c) {
    double a = (box_.lo[main] + c * cell_[main] - origin[main]) / dm;
    double b = (box_.lo[main] + (c + 1) * cell_[main] - origin[main]) / dm;
    if (a > b) std::swap(a, b);
    a = std::fmax(a - slack, s0);
    b = std::fmin(b + slack, s1);
    if (a > b) continue;
    int lo[3], hi[3];
    lo[main] = hi[main] = c;
    for (int axis = 0; axis < 3; ++axis) {
      if (axis == main) continue;
      const double xa = origin[axis] + a * direction[axis], xb = origin[axis] + b * direction[axis];
      lo[axis] = cellOf(axis, std::fmin(xa, xb) - pad_);
      hi[axis] = cellOf(axis, std::fmax(xa, xb) + pad_);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int m = lo[0]; m <= hi[0]; ++m) take(m, j, k);
  }
}

}  // namespace penumbra
