#pragma once
// Calculation grids on scene polygons, as lighting engineers lay them
// (EN 12464-1): a regular grid over the polygon's bounding rectangle in its
// own plane, one point at the centre of each cell, kept when it lies in the
// closed polygon.

#include <vector>

#include "geometry/Vec3.h"
#include "scene/Scene.h"

namespace penumbra {

/// EN 12464-1 maximum grid spacing p = 0.2 · 5^log10(d) metres for a task
/// area whose longer side is d metres, capped at 10 m. Throws
/// std::invalid_argument unless d > 0 and finite.
double en12464GridSpacing(double longerSide);

struct SensorGrid {
  struct Point {
    Vec3 position;  ///< world coordinates, on the polygon's plane
    int column = 0; ///< along `u`, from 0
    int row = 0;    ///< along `v`, from 0
  };

  int polygonId = 0;
  /// In-plane frame: unit axes with cross(u, v) = the polygon's normal. For a
  /// wall-like polygon v is the world's up (+z) projected onto the plane; for
  /// a floor or table (|normal.z| >= 0.9) u is the world's +x projected.
  Vec3 u, v;
  /// Corner (minimum u, minimum v) of the bounding rectangle, in the plane.
  Vec3 corner;
  double width = 0.0, height = 0.0;  ///< bounding rectangle along u and v
  /// The largest cell side allowed (EN 12464-1's p, or the caller's value).
  double spacing = 0.0;
  int columns = 0, rows = 0;               ///< ceil(width / spacing), ceil(height / spacing)
  double cellWidth = 0.0, cellHeight = 0.0;  ///< width / columns, height / rows
  /// Cell centres inside the closed polygon, row by row (row 0 at minimum v),
  /// each row by increasing column.
  std::vector<Point> points;

  /// Index of cell (column, row) in a row-major columns x rows raster.
  int cellIndex(const Point& p) const { return p.row * columns + p.column; }
};

/// Lays the grid on `polygon`. `spacing` <= 0 asks for EN 12464-1's spacing
/// for the longer side of the bounding rectangle. Cells are as large as
/// possible but no larger than the spacing, so near square. Throws
/// std::invalid_argument for a non-finite spacing, std::length_error
/// (naming the polygon) when the grid would have more than `maxCells` cells.
SensorGrid layoutSensorGrid(const ScenePolygon& polygon, double spacing = 0.0,
                            long maxCells = 4'000'000);

/// The polygons a sensor grid is laid on by default: the floor (polygons
/// facing up, normal.z > 0.99, at the lowest height any such polygon has)
/// and the top of every object named "desk" (any case: its up-facing
/// polygons at their highest height, i.e. without leg tops hidden under the
/// board). Heights compare within 1e-6 of the scene size. Sorted by id.
std::vector<int> defaultSensorPolygons(const Scene& scene, const FrameGeometry& frame);

}  // namespace penumbra
