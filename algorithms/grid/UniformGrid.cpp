#include "grid/UniformGrid.h"

#include "grid/SortedUnique.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "geometry/PolygonTriangulation.h"
#include "scene/PolygonPlane.h"

namespace penumbra {
namespace {

const std::vector<int> kNoVoxels;

Vec3 newellNormal(const std::vector<Vec3>& polygon) {
  Vec3 n;
  const std::size_t count = polygon.size();
  for (std::size_t i = 0; i < count; ++i)
    n += cross(polygon[i] - polygon[0], polygon[(i + 1) % count] - polygon[0]);
  return n;
}

// A separating axis with the polygon's projection onto it, which does not
// depend on the voxel tested.
struct Axis {
  Vec3 direction;
  double lo, hi;  ///< polygon projection, widened by the rounding bound
};

// The separating-axis candidates of a convex polygon against axis-aligned
// boxes: its normal and each edge crossed with the three box axes (the box
// normals are the bounding-box overlap the caller has ensured). The vertices'
// projections bound the projection of their convex hull, so any separation
// found is genuine for the hull.
std::vector<Axis> separatingAxes(const std::vector<Vec3>& polygon, const Vec3& normal, double magnitude) {
  std::vector<Vec3> directions;
  if (normal != Vec3() && isFinite(normal)) directions.push_back(normal);
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 e = polygon[(i + 1) % n] - polygon[i];
    for (const Vec3& axis : {Vec3(0, e.z, -e.y), Vec3(-e.z, 0, e.x), Vec3(e.y, -e.x, 0)})
      if (axis != Vec3()) directions.push_back(axis);
  }
  std::vector<Axis> axes;
  axes.reserve(directions.size());
  for (const Vec3& d : directions) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const Vec3& p : polygon) {
      lo = std::fmin(lo, dot(p, d));
      hi = std::fmax(hi, dot(p, d));
    }
    // Rounding of three products and their sum, on both sides of the test.
    const double slack = 64 * DBL_EPSILON * (std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z)) * magnitude;
    axes.push_back({d, lo - slack, hi + slack});
  }
  return axes;
}

bool separated(const std::vector<Axis>& axes, const Vec3& lo, const Vec3& hi) {
  for (const Axis& axis : axes) {
    double boxLo = 0, boxHi = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = axis.direction[k] * lo[k], b = axis.direction[k] * hi[k];
      boxLo += std::fmin(a, b);
      boxHi += std::fmax(a, b);
    }
    if (axis.hi < boxLo || boxHi < axis.lo) return true;
  }
  return false;
}

// Convex when every turn agrees with the normal. Misjudging a nearly
// collinear vertex either way stays conservative: a convex polygon taken for
// non-convex is triangulated, a non-convex one taken for convex is covered by
// its hull.
bool looksConvex(const std::vector<Vec3>& polygon, const Vec3& normal) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& prev = polygon[(i + n - 1) % n];
    const Vec3& next = polygon[(i + 1) % n];
    if (dot(cross(polygon[i] - prev, next - polygon[i]), normal) < 0) return false;
  }
  return true;
}

/// Removes one occurrence; the list's order is not kept (readers sort:
/// sortedUnion), so nothing behind it shifts.
void eraseValue(std::vector<int>& list, int value) {
  const auto it = std::find(list.begin(), list.end(), value);
  if (it == list.end()) return;
  *it = list.back();
  list.pop_back();
}

std::size_t listBytes(const std::vector<std::vector<int>>& lists) {
  std::size_t bytes = 0;
  for (const auto& list : lists) bytes += list.capacity() * sizeof(int);
  return bytes;
}

std::size_t listBytes(const std::unordered_map<int, std::vector<int>>& lists) {
  std::size_t bytes = 0;
  for (const auto& entry : lists) bytes += entry.second.capacity() * sizeof(int);
  return bytes;
}

std::vector<int> sortedUnion(const std::vector<std::vector<int>>& lists, const std::vector<int>& voxels) {
  std::vector<int> ids;
  std::size_t total = 0;
  for (int v : voxels) total += lists.at(v).size();
  ids.reserve(total);
  for (int v : voxels) ids.insert(ids.end(), lists.at(v).begin(), lists.at(v).end());
  sortUnique(ids);
  return ids;
}

}  // namespace

UniformGrid::UniformGrid(const Box3& bounds, std::array<int, 3> resolution) : resolution_(resolution) {
  if (bounds.empty() || !isFinite(bounds.lo) || !isFinite(bounds.hi))
    throw std::invalid_argument("UniformGrid: empty or non-finite bounds");
  for (int r : resolution)
    if (r < 1) throw std::invalid_argument("UniformGrid: resolution " + std::to_string(r) + " < 1");
  const double diagonal = bounds.diagonal();
  const double pad = 1e-3 * (diagonal > 0 ? diagonal : std::fmax(1.0, maxAbs(bounds.lo)));
  bounds_.add(bounds.lo - Vec3(pad, pad, pad));
  bounds_.add(bounds.hi + Vec3(pad, pad, pad));
  magnitude_ = std::fmax(maxAbs(bounds_.lo), maxAbs(bounds_.hi));
  for (int axis = 0; axis < 3; ++axis) {
    const int n = resolution_[axis];
    cell_[axis] = (bounds_.hi[axis] - bounds_.lo[axis]) / n;
    planes_[axis].resize(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i < n; ++i) planes_[axis][i] = bounds_.lo[axis] + i * cell_[axis];
    planes_[axis][n] = bounds_.hi[axis];
  }
  polygons_.resize(static_cast<std::size_t>(voxelCount()));
  surfaces_.resize(static_cast<std::size_t>(voxelCount()));
}

std::array<int, 3> UniformGrid::voxelCoords(int voxel) const {
  const int i = voxel % resolution_[0];
  const int rest = voxel / resolution_[0];
  return {i, rest % resolution_[1], rest / resolution_[1]};
}

Box3 UniformGrid::voxelBounds(int voxel) const {
  const std::array<int, 3> c = voxelCoords(voxel);
  Box3 box;
  box.lo = {planes_[0][c[0]], planes_[1][c[1]], planes_[2][c[2]]};
  box.hi = {planes_[0][c[0] + 1], planes_[1][c[1] + 1], planes_[2][c[2] + 1]};
  return box;
}

int UniformGrid::voxelContaining(const Vec3& p) const {
  std::array<int, 3> c;
  for (int axis = 0; axis < 3; ++axis) {
    int last;
    cellRange(axis, p[axis], p[axis], 0.0, c[axis], last);
    if (c[axis] > last) return -1;
  }
  return voxelIndex(c[0], c[1], c[2]);
}

void UniformGrid::cellRange(int axis, double lo, double hi, double tol, int& first, int& last) const {
  const int n = resolution_[axis];
  const std::vector<double>& planes = planes_[axis];
  // A guess from the cell size, then exact adjustment against the planes
  // themselves, so every query agrees with voxelBounds.
  auto guess = [&](double x) {
    const double g = std::floor((x - planes[0]) / cell_[axis]);
    if (!(g >= 0)) return 0;
    return g > n - 1 ? n - 1 : static_cast<int>(g);
  };
  first = guess(lo);
  while (first > 0 && planes[first] + tol >= lo) --first;
  while (first < n && planes[first + 1] + tol < lo) ++first;
  last = guess(hi);
  while (last < n - 1 && planes[last + 1] - tol <= hi) ++last;
  while (last >= 0 && planes[last] - tol > hi) --last;
}

std::vector<int> UniformGrid::voxelsOfConvexPolygon(const std::vector<Vec3>& polygon) const {
  std::vector<int> voxels;
  if (polygon.empty()) return voxels;
  Box3 box;
  double magnitude = magnitude_;
  for (const Vec3& p : polygon) {
    if (!isFinite(p)) throw std::invalid_argument("UniformGrid: non-finite polygon vertex");
    box.add(p);
    magnitude = std::fmax(magnitude, maxAbs(p));
  }
  std::array<int, 3> first, last;
  std::array<double, 3> tol;
  for (int axis = 0; axis < 3; ++axis) {
    tol[axis] = tolerance(axis, magnitude);
    cellRange(axis, box.lo[axis], box.hi[axis], tol[axis], first[axis], last[axis]);
    if (first[axis] > last[axis]) return voxels;
  }
  const Vec3 normal = newellNormal(polygon);
  const std::vector<Axis> axes = separatingAxes(polygon, normal, magnitude);
  auto test = [&](int i, int j, int k) {
    const Vec3 lo(planes_[0][i] - tol[0], planes_[1][j] - tol[1], planes_[2][k] - tol[2]);
    const Vec3 hi(planes_[0][i + 1] + tol[0], planes_[1][j + 1] + tol[1], planes_[2][k + 1] + tol[2]);
    if (!separated(axes, lo, hi)) voxels.push_back(voxelIndex(i, j, k));
  };

  if (normal == Vec3() || !isFinite(normal)) {
    // No plane to restrict the columns with (collinear points): every voxel
    // of the bounding box goes to the separating-axis test.
    for (int k = first[2]; k <= last[2]; ++k)
      for (int j = first[1]; j <= last[1]; ++j)
        for (int i = first[0]; i <= last[0]; ++i) test(i, j, k);
    std::sort(voxels.begin(), voxels.end());
    return voxels;
  }

  // Columns along the normal's dominant axis w: over the column's rectangle
  // the slab between the vertices' extreme planes spans a w-interval, and
  // only the voxels of that interval can meet the polygon.
  const int w = dominantAxis(normal), u = (w + 1) % 3, v = (w + 2) % 3;
  double dLo = HUGE_VAL, dHi = -HUGE_VAL;
  for (const Vec3& p : polygon) {
    dLo = std::fmin(dLo, dot(normal, p));
    dHi = std::fmax(dHi, dot(normal, p));
  }
  const double normalL1 = std::fabs(normal.x) + std::fabs(normal.y) + std::fabs(normal.z);
  const double slack = 64 * DBL_EPSILON * magnitude * normalL1 / std::fabs(normal[w]) + tol[w];
  std::array<int, 3> c;
  for (c[u] = first[u]; c[u] <= last[u]; ++c[u])
    for (c[v] = first[v]; c[v] <= last[v]; ++c[v]) {
      double sLo = HUGE_VAL, sHi = -HUGE_VAL;
      for (double xu : {planes_[u][c[u]] - tol[u], planes_[u][c[u] + 1] + tol[u]})
        for (double xv : {planes_[v][c[v]] - tol[v], planes_[v][c[v] + 1] + tol[v]}) {
          const double s = normal[u] * xu + normal[v] * xv;
          sLo = std::fmin(sLo, s);
          sHi = std::fmax(sHi, s);
        }
      double wLo = (dLo - sHi) / normal[w], wHi = (dHi - sLo) / normal[w];
      if (wLo > wHi) std::swap(wLo, wHi);
      int kFirst, kLast;
      cellRange(w, wLo - slack, wHi + slack, tol[w], kFirst, kLast);
      for (c[w] = std::max(kFirst, first[w]); c[w] <= std::min(kLast, last[w]); ++c[w])
        test(c[0], c[1], c[2]);
    }
  std::sort(voxels.begin(), voxels.end());
  return voxels;
}

std::vector<int> UniformGrid::voxelsOfPolygonPieces(const std::vector<Vec3>& polygon) const {
  if (polygon.size() <= 3) return voxelsOfConvexPolygon(polygon);
  const PolygonPlane plane = polygonPlane(polygon);
  if (plane.normal == Vec3() || looksConvex(polygon, plane.normal)) return voxelsOfConvexPolygon(polygon);
  // Triangles fit a non-convex polygon more tightly than its hull; they are
  // used only when they account for its whole area.
  const std::vector<std::array<int, 3>> triangles = triangulatePolygon(polygon, plane.normal);
  std::vector<int> voxels;
  double area = 0;
  for (const auto& t : triangles) {
    const std::vector<Vec3> triangle{polygon[t[0]], polygon[t[1]], polygon[t[2]]};
    area += 0.5 * norm(cross(triangle[1] - triangle[0], triangle[2] - triangle[0]));
    const std::vector<int> piece = voxelsOfConvexPolygon(triangle);
    voxels.insert(voxels.end(), piece.begin(), piece.end());
  }
  if (!(std::fabs(area - plane.area) <= 1e-9 * plane.area)) return voxelsOfConvexPolygon(polygon);
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  return voxels;
}

void UniformGrid::insertPolygon(int id, const std::vector<Vec3>& polygon) {
  removePolygon(id);
  std::vector<int> voxels = voxelsOfPolygonPieces(polygon);
  for (int v : voxels) polygons_[v].push_back(id);
  polygonVoxels_[id] = std::move(voxels);
}

void UniformGrid::removePolygon(int id) {
  const auto it = polygonVoxels_.find(id);
  if (it == polygonVoxels_.end()) return;
  for (int v : it->second) eraseValue(polygons_[v], id);
  polygonVoxels_.erase(it);
}

const std::vector<int>& UniformGrid::voxelsOfPolygon(int id) const {
  const auto it = polygonVoxels_.find(id);
  return it == polygonVoxels_.end() ? kNoVoxels : it->second;
}

void UniformGrid::addSurface(int voxel, int surfaceId) { addSurface(std::vector<int>{voxel}, surfaceId); }

void UniformGrid::addSurface(const std::vector<int>& voxels, int surfaceId) {
  // A voxel lists the surface exactly when the surface lists the voxel, so
  // repeats are found among the surface's own voxels (kept sorted), not by
  // searching the voxel's list (thousands of surfaces long in a large scene:
  // quadratic); sorting costs no allocation per voxel, as a hash set did.
  for (int voxel : voxels)
    if (voxel < 0 || voxel >= voxelCount())
      throw std::out_of_range("UniformGrid::addSurface: no voxel " + std::to_string(voxel));
  std::vector<int> fresh = voxels;
  std::sort(fresh.begin(), fresh.end());
  fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
  const auto known = surfaceVoxels_.find(surfaceId);
  if (known != surfaceVoxels_.end()) {
    const std::vector<int>& mine = known->second;
    fresh.erase(std::remove_if(fresh.begin(), fresh.end(),
                               [&](int v) { return std::binary_search(mine.begin(), mine.end(), v); }),
                fresh.end());
  }
  if (fresh.empty()) return;
  for (int voxel : fresh) {
    std::vector<int>& list = surfaces_[voxel];
    const std::size_t capacity = list.capacity();
    list.push_back(surfaceId);
    surfaceListBytes_ += (list.capacity() - capacity) * sizeof(int);
  }
  std::vector<int>& mine = surfaceVoxels_[surfaceId];
  const std::size_t before = mine.size(), capacity = mine.capacity();
  mine.insert(mine.end(), fresh.begin(), fresh.end());
  std::inplace_merge(mine.begin(), mine.begin() + static_cast<std::ptrdiff_t>(before), mine.end());
  surfaceListBytes_ += (mine.capacity() - capacity) * sizeof(int);
}

void UniformGrid::removeSurface(int surfaceId) { removeSurfaces({surfaceId}); }

void UniformGrid::removeSurfaces(const std::vector<int>& surfaceIds) {
  std::vector<char> gone;  // by id
  std::vector<int> voxels;
  for (int id : surfaceIds) {
    const auto it = surfaceVoxels_.find(id);
    if (it == surfaceVoxels_.end()) continue;
    if (id >= static_cast<int>(gone.size())) gone.resize(id + 1, 0);
    gone[id] = 1;
    voxels.insert(voxels.end(), it->second.begin(), it->second.end());
    surfaceListBytes_ -= it->second.capacity() * sizeof(int);
    surfaceVoxels_.erase(it);
  }
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  const int bound = static_cast<int>(gone.size());
  for (int v : voxels) {
    std::vector<int>& list = surfaces_[v];
    list.erase(std::remove_if(list.begin(), list.end(), [&](int id) { return id < bound && gone[id]; }), list.end());
  }
}

const std::vector<int>& UniformGrid::voxelsOfSurface(int surfaceId) const {
  const auto it = surfaceVoxels_.find(surfaceId);
  return it == surfaceVoxels_.end() ? kNoVoxels : it->second;
}

std::vector<int> UniformGrid::voxelsOfBox(const Box3& box) const {
  std::array<int, 3> lo{}, hi{};
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = std::max(0, static_cast<int>(std::floor((box.lo[axis] - bounds_.lo[axis]) / cell_[axis])) - 1);
    hi[axis] = std::min(resolution_[axis] - 1,
                        static_cast<int>(std::floor((box.hi[axis] - bounds_.lo[axis]) / cell_[axis])) + 1);
    if (lo[axis] > hi[axis]) return {};
  }
  std::vector<int> voxels;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) voxels.push_back(voxelIndex(i, j, k));
  return voxels;
}

std::vector<int> UniformGrid::polygonsNear(const std::vector<int>& voxels) const {
  return sortedUnion(polygons_, voxels);
}

std::vector<int> UniformGrid::surfacesNear(const std::vector<int>& voxels) const {
  return sortedUnion(surfaces_, voxels);
}

std::size_t UniformGrid::polygonListBytes() const { return listBytes(polygons_) + listBytes(polygonVoxels_); }

std::size_t UniformGrid::surfaceListBytesRecounted() const { return listBytes(surfaces_) + listBytes(surfaceVoxels_); }

}  // namespace penumbra
