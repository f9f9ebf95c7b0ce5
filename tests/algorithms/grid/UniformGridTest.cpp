// UniformGrid: every voxel query is checked against brute force with CGAL's
// exact do_intersect on each voxel's closed box (never a miss), on random
// input and on the ties that break naive code (grid planes, lines, corners).

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <set>

#include "grid/UniformGrid.h"

namespace penumbra {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

K::Point_3 point(const Vec3& p) { return {p.x, p.y, p.z}; }
K::Iso_cuboid_3 cuboid(const Box3& box) { return {point(box.lo), point(box.hi)}; }

Box3 box(const Vec3& lo, const Vec3& hi) {
  Box3 b;
  b.add(lo);
  b.add(hi);
  return b;
}

Box3 widened(const Box3& b, double relative) {
  const Vec3 pad = (b.hi - b.lo) * relative;
  return box(b.lo - pad, b.hi + pad);
}

/// Whether the closed box meets the convex polygon, exactly (fan triangles).
bool meetsConvex(const Box3& b, const std::vector<Vec3>& polygon) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    if (CGAL::do_intersect(K::Triangle_3(point(polygon[0]), point(polygon[i]), point(polygon[i + 1])), cuboid(b)))
      return true;
  return false;
}

/// Brute force: every voxel of the grid.
std::set<int> exactVoxelsOfConvex(const UniformGrid& grid, const std::vector<Vec3>& polygon) {
  std::set<int> voxels;
  for (int v = 0; v < grid.voxelCount(); ++v)
    if (meetsConvex(grid.voxelBounds(v), polygon)) voxels.insert(v);
  return voxels;
}

/// Voxels listed beyond the exact ones must be ties within rounding: they
/// meet the polygon once widened by 1e-6 of a cell.
void expectExtrasAreTies(const UniformGrid& grid, const std::vector<int>& listed, const std::set<int>& truth,
                         const std::vector<Vec3>& polygon) {
  for (int v : listed) {
    if (truth.count(v)) continue;
    EXPECT_TRUE(meetsConvex(widened(grid.voxelBounds(v), 1e-6), polygon)) << "voxel " << v << " is far";
  }
}

std::set<int> exactVoxelsOfSegment(const UniformGrid& grid, const Vec3& a, const Vec3& b) {
  std::set<int> voxels;
  for (int v = 0; v < grid.voxelCount(); ++v) {
    const K::Iso_cuboid_3 c = cuboid(grid.voxelBounds(v));
    const bool hit = a == b ? !c.has_on_unbounded_side(point(a))
                            : CGAL::do_intersect(K::Segment_3(point(a), point(b)), c);
    if (hit) voxels.insert(v);
  }
  return voxels;
}

/// The parameter interval of a→b inside `box` widened by `pad` (slab clip in
/// double); empty (lo > hi) when it misses.
std::pair<double, double> clip(const Vec3& a, const Vec3& b, const Box3& box, double pad) {
  double lo = 0, hi = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = b[axis] - a[axis];
    const double l = box.lo[axis] - pad, h = box.hi[axis] + pad;
    if (d == 0) {
      if (a[axis] < l || a[axis] > h) return {1, 0};
      continue;
    }
    double t0 = (l - a[axis]) / d, t1 = (h - a[axis]) / d;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return {lo, hi};
}

/// Grid plane coordinates of `axis`, read back from voxelBounds.
std::vector<double> planes(const UniformGrid& grid, int axis) {
  std::vector<double> result;
  const auto r = grid.resolution();
  for (int i = 0; i < r[axis]; ++i) {
    std::array<int, 3> c{0, 0, 0};
    c[axis] = i;
    result.push_back(grid.voxelBounds(grid.voxelIndex(c[0], c[1], c[2])).lo[axis]);
  }
  result.push_back(grid.bounds().hi[axis]);
  return result;
}

UniformGrid tenCube() { return UniformGrid(box({0, 0, 0}, {10, 10, 10})); }

TEST(UniformGrid, IndexingRoundTripsAndVoxelsTileThePaddedBounds) {
  const UniformGrid grid(box({-3.7, 0, 2}, {12.1, 5, 2.5}), {7, 11, 5});
  EXPECT_EQ(grid.resolution(), (std::array<int, 3>{7, 11, 5}));
  EXPECT_EQ(grid.voxelCount(), 7 * 11 * 5);
  EXPECT_LT(grid.bounds().lo.x, -3.7);
  EXPECT_GT(grid.bounds().hi.z, 2.5);
  double volume = 0;
  for (int v = 0; v < grid.voxelCount(); ++v) {
    const auto c = grid.voxelCoords(v);
    EXPECT_EQ(grid.voxelIndex(c[0], c[1], c[2]), v);
    const Box3 b = grid.voxelBounds(v);
    volume += (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z);
    if (c[0] + 1 < 7) {
      EXPECT_EQ(b.hi.x, grid.voxelBounds(grid.voxelIndex(c[0] + 1, c[1], c[2])).lo.x);
    }
    EXPECT_EQ(grid.voxelContaining(b.center()), v);
  }
  const Box3 all = grid.bounds();
  EXPECT_NEAR(volume, (all.hi.x - all.lo.x) * (all.hi.y - all.lo.y) * (all.hi.z - all.lo.z), 1e-9);
  EXPECT_EQ(grid.voxelContaining({100, 0, 2}), -1);
  EXPECT_EQ(UniformGrid(box({0, 0, 0}, {1, 1, 1})).resolution(), (std::array<int, 3>{15, 15, 15}));
}

TEST(UniformGrid, RefusesEmptyBoundsBadResolutionAndNonFinitePoints) {
  EXPECT_THROW(UniformGrid(Box3{}), std::invalid_argument);
  EXPECT_THROW(UniformGrid(box({0, 0, 0}, {1, 1, 1}), {15, 0, 15}), std::invalid_argument);
  EXPECT_NO_THROW(UniformGrid(box({1, 1, 1}, {1, 1, 1})));  // a point still gets a grid
  const UniformGrid grid(box({0, 0, 0}, {1, 1, 1}));
  const Vec3 nan(std::nan(""), 0, 0);
  EXPECT_THROW(grid.walkSegment(nan, {1, 1, 1}, [](int) {}), std::invalid_argument);
  EXPECT_THROW(grid.voxelsOfConvexPolygon({{0, 0, 0}, nan, {1, 1, 0}}), std::invalid_argument);
}

TEST(UniformGrid, PolygonListsNeverMissRandomTriangles) {
  UniformGrid grid = tenCube();
  const std::vector<double> px = planes(grid, 0), py = planes(grid, 1), pz = planes(grid, 2);
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> inside(-1, 11), unit(-1, 1);
  std::vector<std::vector<Vec3>> triangles;
  for (int t = 0; t < 120; ++t) {
    const double scale = std::array<double, 3>{0.05, 0.8, 4}[t % 3];
    const Vec3 c(inside(random), inside(random), inside(random));
    std::vector<Vec3> tri;
    for (int k = 0; k < 3; ++k) tri.push_back(c + Vec3(unit(random), unit(random), unit(random)) * scale);
    triangles.push_back(tri);
  }
  // Ties: in a grid plane, an edge on a grid line, a vertex on a corner, a
  // triangle touching a voxel only at its corner, one on the padded boundary.
  auto corner = [&](int i, int j, int k) { return Vec3(px[i], py[j], pz[k]); };
  triangles.push_back({corner(3, 2, 5), corner(6, 2, 5), corner(3, 7, 5)});
  triangles.push_back({corner(4, 4, 1), corner(4, 4, 9), corner(1, 9, 3)});
  const Vec3 c7 = corner(7, 7, 7), c2 = corner(2, 2, 2);
  triangles.push_back({c7, c7 + Vec3(0.3, 0.1, 0.2), c7 + Vec3(0.1, 0.3, 0.4)});
  triangles.push_back({c2, c2 - Vec3(0.5, 0.2, 0.1), c2 - Vec3(0.1, 0.6, 0.3)});
  triangles.push_back({corner(0, 0, 0), corner(15, 0, 0), corner(0, 15, 0)});
  const Vec3 top = corner(0, 0, 15);
  triangles.push_back({top + Vec3(2, 2, 0), top + Vec3(2.5, 9, 0), top + Vec3(9, 9, 0)});
  for (std::size_t id = 0; id < triangles.size(); ++id) grid.insertPolygon(static_cast<int>(id), triangles[id]);

  std::size_t exact = 0, listed = 0;
  for (std::size_t id = 0; id < triangles.size(); ++id) {
    const std::set<int> truth = exactVoxelsOfConvex(grid, triangles[id]);
    for (int v : truth) {
      const auto& list = grid.polygonsInVoxel(v);
      EXPECT_NE(std::find(list.begin(), list.end(), static_cast<int>(id)), list.end())
          << "triangle " << id << " missing from voxel " << v;
    }
    expectExtrasAreTies(grid, grid.voxelsOfPolygon(static_cast<int>(id)), truth, triangles[id]);
    exact += truth.size();
    listed += grid.voxelsOfPolygon(static_cast<int>(id)).size();
  }
  // Conservative, but not wildly so: the widening is 1e-9 of a cell.
  EXPECT_LE(listed, exact + exact / 20);
}

TEST(UniformGrid, NonConvexPolygonIsListedTriangleByTriangle) {
  UniformGrid grid = tenCube();
  // An L in the plane z = 5.1, notch over x, y in (3, 9).
  const std::vector<Vec3> l{{1, 1, 5.1}, {9, 1, 5.1}, {9, 3, 5.1}, {3, 3, 5.1}, {3, 9, 5.1}, {1, 9, 5.1}};
  grid.insertPolygon(7, l);
  std::set<int> truth;
  for (int i = 1; i + 1 < 6; ++i)  // a fan from l[0] covers this L exactly
    for (int v : exactVoxelsOfConvex(grid, {l[0], l[i], l[i + 1]})) truth.insert(v);
  for (int v : truth) EXPECT_EQ(grid.polygonsInVoxel(v), std::vector<int>{7}) << v;
  EXPECT_TRUE(grid.polygonsInVoxel(grid.voxelContaining({7, 7, 5.1})).empty());
  EXPECT_EQ(grid.voxelsOfPolygon(7).size(), truth.size());
}

TEST(UniformGrid, ConvexPolygonVoxelsAreConservative) {
  const UniformGrid grid(box({-2, 0, 1}, {8, 6, 9}), {15, 9, 12});
  const std::vector<double> px = planes(grid, 0), py = planes(grid, 1), pz = planes(grid, 2);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1), angle(0, 6.283185307179586);
  std::vector<std::vector<Vec3>> polygons;
  for (int t = 0; t < 60; ++t) {
    // Points on an ellipse in a random plane, in angular order: convex.
    const Vec3 c(3 + 6 * unit(random), 3 + 4 * unit(random), 5 + 5 * unit(random));
    const Vec3 n = normalized(Vec3(unit(random), unit(random), unit(random)));
    const Vec3 e1 = normalized(cross(n, std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 e2 = cross(n, e1);
    const double r1 = std::array<double, 3>{0.3, 2, 12}[t % 3], r2 = r1 * (0.2 + 0.8 * std::fabs(unit(random)));
    std::vector<double> angles(3 + t % 6);
    for (double& a : angles) a = angle(random);
    std::sort(angles.begin(), angles.end());
    std::vector<Vec3> polygon;
    for (double a : angles) polygon.push_back(c + e1 * (r1 * std::cos(a)) + e2 * (r2 * std::sin(a)));
    polygons.push_back(polygon);
  }
  // A wedge-sized quad through the whole grid, one in a grid plane, one
  // diagonally through a column of grid lines, one touching a corner only.
  auto corner = [&](int i, int j, int k) { return Vec3(px[i], py[j], pz[k]); };
  polygons.push_back({{-10, -10, 2}, {20, -10, 3}, {20, 20, 8}, {-10, 20, 7}});
  polygons.push_back({corner(2, 1, 4), corner(2, 6, 4), corner(2, 6, 9), corner(2, 1, 9)});
  polygons.push_back({corner(5, 3, 2), corner(5, 3, 8), corner(9, 7, 8), corner(9, 7, 2)});
  const Vec3 c = corner(6, 4, 6);
  polygons.push_back({c, c - Vec3(1, 0.5, 0.2), c - Vec3(0.7, 1, 0.8)});
  for (const auto& polygon : polygons) {
    const std::vector<int> found = grid.voxelsOfConvexPolygon(polygon);
    EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
    EXPECT_EQ(std::adjacent_find(found.begin(), found.end()), found.end());
    const std::set<int> truth = exactVoxelsOfConvex(grid, polygon);
    for (int v : truth) EXPECT_TRUE(std::binary_search(found.begin(), found.end(), v)) << "missed voxel " << v;
    // The quad through grid corners touches the corners' other voxels in
    // exact arithmetic only: they are listed, as ties.
    expectExtrasAreTies(grid, found, truth, polygon);
  }
}

TEST(UniformGrid, WalkSegmentVisitsEveryTouchedVoxelOnceInOrder) {
  const UniformGrid grid(box({0, 0, 0}, {10, 8, 6}), {15, 12, 9});
  const std::vector<double> px = planes(grid, 0), py = planes(grid, 1), pz = planes(grid, 2);
  std::vector<std::pair<Vec3, Vec3>> segments;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> x(-2, 12), y(-2, 10), z(-2, 8), unit(-1, 1);
  for (int s = 0; s < 150; ++s) {
    const Vec3 a(x(random), y(random), z(random));
    const double length = std::array<double, 3>{0.2, 2, 15}[s % 3];
    segments.push_back({a, a + normalized(Vec3(unit(random), unit(random), unit(random))) * length});
  }
  segments.push_back({{-1, 3.3, pz[4]}, {11, 5.1, pz[4]}});                    // inside a grid plane
  segments.push_back({{px[3], py[5], -1}, {px[3], py[5], 7}});                  // along a grid line
  segments.push_back({{px[2], py[2], pz[2]}, {px[8], py[8], pz[8]}});           // through grid corners
  segments.push_back({{px[1] - 0.1, py[1] - 0.1, pz[1] - 0.1}, {px[1], py[1], pz[1]}});  // ends on a corner
  segments.push_back({{px[4], py[4], pz[4]}, {px[4], py[4], pz[4]}});           // a point on a corner
  segments.push_back({{2.2, 3.3, 1.1}, {2.2, 3.3, 1.1}});                       // a point in a voxel
  segments.push_back({{-5, -5, -5}, {-1, 20, -3}});                             // outside
  segments.push_back({{-5, 3.3, 2.2}, {20, 3.3, 2.2}});                         // axis-parallel, through
  segments.push_back({{11, py[6], pz[3]}, {-3, py[6], pz[3]}});                 // backwards along a grid line
  segments.push_back({{px[15], 1, 1}, {px[15], 7, 5}});                         // on the outer boundary

  const double cell = 10.0 / 15;
  for (const auto& [a, b] : segments) {
    std::vector<int> visited;
    grid.walkSegment(a, b, [&](int v) { visited.push_back(v); });
    const std::set<int> unique(visited.begin(), visited.end());
    EXPECT_EQ(unique.size(), visited.size()) << "a voxel visited twice, " << a << " → " << b;
    for (int v : exactVoxelsOfSegment(grid, a, b))
      EXPECT_TRUE(unique.count(v)) << "missed voxel " << v << " of " << a << " → " << b;
    double previous = -1;
    for (int v : visited) {
      // Every visit is near the segment, and true hits come in order.
      const auto [lo, hi] = clip(a, b, grid.voxelBounds(v), 1e-6 * cell);
      EXPECT_LE(lo, hi) << "voxel " << v << " far from " << a << " → " << b;
      const auto [exactLo, exactHi] = clip(a, b, grid.voxelBounds(v), 0);
      if (exactLo <= exactHi) {
        EXPECT_GE(exactLo, previous - 1e-9) << "out of order, " << a << " → " << b;
        previous = exactLo;
      }
    }
  }
}

TEST(UniformGrid, WalkSegmentStopsWhenTheVisitorSaysSo) {
  const UniformGrid grid = tenCube();
  int visits = 0;
  grid.walkSegment({0.1, 0.1, 0.1}, {9.9, 9.9, 9.9}, [&](int) { return ++visits < 3; });
  EXPECT_EQ(visits, 3);
}

TEST(UniformGrid, SurfacesAreAddedOnceAndRemovedEverywhere) {
  UniformGrid grid = tenCube();
  const std::vector<int> wedge = grid.voxelsOfConvexPolygon({{0, 0, 5}, {10, 0, 5}, {10, 10, 6}});
  ASSERT_FALSE(wedge.empty());
  grid.addSurface(wedge, 1);
  grid.addSurface(wedge, 1);  // repeats are ignored
  grid.addSurface(wedge.front(), 2);
  grid.addSurface(10, 3);
  EXPECT_EQ(grid.voxelsOfSurface(1), wedge);
  EXPECT_EQ(grid.surfacesInVoxel(wedge.front()), (std::vector<int>{1, 2}));
  EXPECT_EQ(grid.surfacesNear({wedge.front(), 10}), (std::vector<int>{1, 2, 3}));
  grid.removeSurface(1);
  for (int v : wedge) EXPECT_EQ(std::count(grid.surfacesInVoxel(v).begin(), grid.surfacesInVoxel(v).end(), 1), 0);
  EXPECT_TRUE(grid.voxelsOfSurface(1).empty());
  EXPECT_EQ(grid.surfacesInVoxel(wedge.front()), std::vector<int>{2});
  EXPECT_EQ(grid.surfacesInVoxel(10), std::vector<int>{3});
  grid.removeSurface(42);  // unknown: nothing happens
  EXPECT_THROW(grid.addSurface(grid.voxelCount(), 5), std::out_of_range);
}

TEST(UniformGrid, ManySurfacesRemovedAtOnceLeaveTheOthers) {
  UniformGrid grid = tenCube();
  const std::vector<int> wedge = grid.voxelsOfConvexPolygon({{0, 0, 5}, {10, 0, 5}, {10, 10, 6}});
  ASSERT_GT(wedge.size(), 2u);
  for (int id = 0; id < 40; ++id) grid.addSurface(id % 2 ? wedge : std::vector<int>{wedge[id % 3]}, id);
  std::vector<int> gone, kept;
  for (int id = 0; id < 40; ++id) (id % 3 == 0 ? gone : kept).push_back(id);
  gone.push_back(3);    // twice
  gone.push_back(500);  // unknown
  grid.removeSurfaces(gone);
  for (int id : gone) EXPECT_TRUE(grid.voxelsOfSurface(id).empty()) << id;
  std::vector<int> left;
  for (int v : wedge) {
    const std::vector<int>& list = grid.surfacesInVoxel(v);
    for (int id : list) EXPECT_NE(id % 3, 0) << "voxel " << v;
    left.insert(left.end(), list.begin(), list.end());
  }
  std::sort(left.begin(), left.end());
  left.erase(std::unique(left.begin(), left.end()), left.end());
  EXPECT_EQ(left, kept);
  EXPECT_EQ(grid.surfacesNear(wedge), kept);
}

TEST(UniformGrid, PolygonsAreReplacedRemovedAndGatheredNear) {
  UniformGrid grid = tenCube();
  grid.insertPolygon(4, {{1, 1, 1}, {2, 1, 1}, {1, 2, 1}});
  grid.insertPolygon(9, {{1, 1, 1.2}, {2, 1, 1.2}, {1, 2, 1.2}});
  const std::vector<int> first = grid.voxelsOfPolygon(4);
  EXPECT_EQ(grid.polygonsNear(first), (std::vector<int>{4, 9}));
  grid.insertPolygon(4, {{8, 8, 8}, {9, 8, 8}, {8, 9, 8}});  // moved
  for (int v : first) EXPECT_EQ(grid.polygonsInVoxel(v), std::vector<int>{9});
  EXPECT_NE(grid.voxelsOfPolygon(4), first);
  grid.removePolygon(4);
  EXPECT_TRUE(grid.voxelsOfPolygon(4).empty());
  EXPECT_EQ(grid.polygonsNear(first), std::vector<int>{9});
  grid.removePolygon(4);  // twice: nothing happens
}

TEST(UniformGrid, MemoryCountersGrowWithTheLists) {
  UniformGrid grid = tenCube();
  const std::size_t polygons0 = grid.polygonListBytes(), surfaces0 = grid.surfaceListBytes();
  grid.insertPolygon(0, {{0, 0, 5}, {10, 0, 5}, {10, 10, 5}, {0, 10, 5}});
  EXPECT_GT(grid.polygonListBytes(), polygons0);
  EXPECT_EQ(grid.surfaceListBytes(), surfaces0);
  grid.addSurface(grid.voxelsOfConvexPolygon({{0, 0, 0}, {10, 10, 10}, {0, 10, 10}}), 0);
  EXPECT_GT(grid.surfaceListBytes(), surfaces0);
}

TEST(UniformGrid, RunningSurfaceListBytesEqualARecountThroughAddsAndRemovals) {
  UniformGrid grid = tenCube();
  for (int id = 0; id < 40; ++id) {
    const double z = 0.25 * id;
    grid.addSurface(grid.voxelsOfConvexPolygon({{0, 0, z}, {10, 0, z}, {10, 10, 10 - z}}), id);
    if (id % 3 == 0) grid.addSurface(grid.voxelsOfConvexPolygon({{0, 5, 0}, {5, 5, 10}, {0, 10, 10}}), id);  // grows its own list
    ASSERT_EQ(grid.surfaceListBytes(), grid.surfaceListBytesRecounted()) << "after adding " << id;
  }
  EXPECT_GT(grid.surfaceListBytes(), 0u);
  grid.removeSurfaces({1, 4, 5, 17, 39, 99});  // 99: never added
  EXPECT_EQ(grid.surfaceListBytes(), grid.surfaceListBytesRecounted());
  for (int id = 0; id < 40; ++id) grid.removeSurface(id);
  EXPECT_EQ(grid.surfaceListBytes(), grid.surfaceListBytesRecounted());
}

TEST(UniformGrid, CastingAWedgeAndWalkingASegmentAreFast) {
  const UniformGrid grid = tenCube();
  const std::vector<Vec3> wedge{{-1, -1, 2}, {11, -1, 3}, {11, 11, 8}, {-1, 11, 7}};
  const int runs = 200;
  auto start = std::chrono::steady_clock::now();
  std::size_t voxels = 0;
  for (int r = 0; r < runs; ++r) voxels += grid.voxelsOfConvexPolygon(wedge).size();
  const double wedgeUs =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / runs;
  start = std::chrono::steady_clock::now();
  std::size_t steps = 0;
  for (int r = 0; r < runs; ++r) grid.walkSegment({0.1, 0.2, 0.3}, {9.7, 9.1, 8.9}, [&](int) { ++steps; });
  const double walkUs =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / runs;
  std::printf("[ timing ] grid-wide wedge: %zu voxels in %.1f us; diagonal walk: %zu voxels in %.2f us\n",
              voxels / runs, wedgeUs, steps / runs, walkUs);
  EXPECT_GT(voxels, 0u);
}

}  // namespace
}  // namespace penumbra
