#include "sampling/SensorGrid.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include <CGAL/Polygon_2_algorithms.h>

#include "geometry/Kernel.h"

namespace penumbra {

namespace {

using Point2 = FilteredKernel::Point_2;

/// Cells needed to cover `length` with cells no longer than `spacing`; the
/// relative slack keeps 5.0 / 0.5 at 10 cells despite rounding.
int cellCount(double length, double spacing) {
  if (!(length > 0.0)) return 1;
  const double cells = std::ceil(length / spacing * (1.0 - 1e-12));
  return std::max(1, static_cast<int>(std::min(cells, 1e7)));
}

bool iequals(const std::string& a, const char* b) {
  const std::string lowered = [&] {
    std::string s = a;
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
  }();
  return lowered == b;
}

}  // namespace

double en12464GridSpacing(double longerSide) {
  if (!(longerSide > 0.0) || !std::isfinite(longerSide))
    throw std::invalid_argument("grid spacing: the longer side must be positive and finite");
  return std::min(10.0, 0.2 * std::pow(5.0, std::log10(longerSide)));
}

SensorGrid layoutSensorGrid(const ScenePolygon& polygon, double spacing, long maxCells) {
  if (!std::isfinite(spacing))
    throw std::invalid_argument("grid spacing must be finite");
  SensorGrid grid;
  grid.polygonId = polygon.id;
  const Vec3& n = polygon.normal;
  if (std::abs(n.z) < 0.9) {
    const Vec3 up{0.0, 0.0, 1.0};
    grid.v = normalized(up - n * dot(up, n));
    grid.u = cross(grid.v, n);
  } else {
    const Vec3 east{1.0, 0.0, 0.0};
    grid.u = normalized(east - n * dot(east, n));
    grid.v = cross(n, grid.u);
  }

  // The polygon in its plane, relative to its centroid.
  std::vector<Point2> loop;
  loop.reserve(polygon.vertices.size());
  double uMin = HUGE_VAL, uMax = -HUGE_VAL, vMin = HUGE_VAL, vMax = -HUGE_VAL;
  for (const Vec3& p : polygon.vertices) {
    const Vec3 d = p - polygon.centroid;
    const double a = dot(d, grid.u), b = dot(d, grid.v);
    loop.emplace_back(a, b);
    uMin = std::min(uMin, a);
    uMax = std::max(uMax, a);
    vMin = std::min(vMin, b);
    vMax = std::max(vMax, b);
  }
  if (loop.size() < 3) return grid;
  grid.width = uMax - uMin;
  grid.height = vMax - vMin;
  grid.corner = polygon.centroid + grid.u * uMin + grid.v * vMin;
  grid.spacing = spacing > 0.0 ? spacing : en12464GridSpacing(std::max(grid.width, grid.height));
  grid.columns = cellCount(grid.width, grid.spacing);
  grid.rows = cellCount(grid.height, grid.spacing);
  if (static_cast<double>(grid.columns) * grid.rows > static_cast<double>(maxCells)) {
    char spacingText[32];
    std::snprintf(spacingText, sizeof spacingText, "%.3g", grid.spacing);
    throw std::length_error("polygon " + std::to_string(polygon.id) + ": a grid of " +
                            std::to_string(grid.columns) + " x " + std::to_string(grid.rows) +
                            " cells at spacing " + spacingText + " m exceeds the limit of " +
                            std::to_string(maxCells) + " cells");
  }
  grid.cellWidth = grid.width / grid.columns;
  grid.cellHeight = grid.height / grid.rows;

  // Topology on the projected doubles with exact predicates: a cell centre
  // on the boundary counts as inside (the contract's polygons are closed).
  for (int row = 0; row < grid.rows; ++row) {
    const double b = vMin + (row + 0.5) * grid.cellHeight;
    for (int column = 0; column < grid.columns; ++column) {
      const double a = uMin + (column + 0.5) * grid.cellWidth;
      const auto side = CGAL::bounded_side_2(loop.begin(), loop.end(), Point2(a, b),
                                             FilteredKernel());
      if (side == CGAL::ON_UNBOUNDED_SIDE) continue;
      grid.points.push_back({polygon.centroid + grid.u * a + grid.v * b, column, row});
    }
  }
  return grid;
}

std::vector<int> defaultSensorPolygons(const Scene& scene, const FrameGeometry& frame) {
  const double tolerance = 1e-6 * scene.size;
  auto facesUp = [](const ScenePolygon& p) { return p.normal.z > 0.99; };

  double floorHeight = HUGE_VAL;
  for (const ScenePolygon& p : frame.polygons)
    if (facesUp(p)) floorHeight = std::min(floorHeight, p.centroid.z);

  // Highest up-facing height of each desk object.
  std::map<int, double> deskTop;
  for (const ScenePolygon& p : frame.polygons) {
    if (!facesUp(p)) continue;
    const auto object = static_cast<std::size_t>(p.objectIndex);
    if (object >= scene.objects.size() || !iequals(scene.objects[object].name, "desk")) continue;
    auto [it, inserted] = deskTop.emplace(p.objectIndex, p.centroid.z);
    if (!inserted) it->second = std::max(it->second, p.centroid.z);
  }

  std::vector<int> ids;
  for (const ScenePolygon& p : frame.polygons) {
    if (!facesUp(p)) continue;
    const bool floor = std::abs(p.centroid.z - floorHeight) <= tolerance;
    const auto desk = deskTop.find(p.objectIndex);
    const bool deskTopFace =
        desk != deskTop.end() && std::abs(p.centroid.z - desk->second) <= tolerance;
    if (floor || deskTopFace) ids.push_back(p.id);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace penumbra
