#pragma once
// Read-only questions the views ask of the held solution, for which the
// filters have no output yet (each is listed in the report of issue 6 as
// something vtkPenumbraShadowState or a filter should offer). They only read
// algorithms/ results (no geometry is computed here beyond assembling what
// the solution holds for display). No Qt. Call them from the GUI thread
// while no ShadowPipeline::compute() runs.

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;
class vtkPenumbraShadowState;
class vtkPenumbraSceneHandle;

namespace penumbra::gui {

using Point3 = std::array<double, 3>;

/// The visible part of one light from a picked point: its backprojection.
struct LightAspect {
  int lightId = 0;
  std::vector<Point3> light;                      ///< the light polygon
  std::vector<std::vector<Point3>> visibleLoops;  ///< on the light's plane
  std::vector<bool> holes;                        ///< per loop
  double irradiance = 0.0;                        ///< this light's part, W/m^2
};

struct PickResult {
  bool ok = false;
  std::string error;
  Point3 point{};
  int polygonId = -1;
  int meshFaceId = -1;         ///< the receiver mesh's face (-1: on an edge, reference used)
  double irradiance = 0.0;     ///< exact, all lights (ShadowSolution::irradiance)
  bool fromFaceAspect = false; ///< loops rebuilt from the face's backprojection (else the reference clipping)
  std::vector<LightAspect> lights;
};

/// Exact irradiance at `point` on the front of `polygonId` and each light's
/// visible part from there: the containing face's backprojection rebuilt at
/// the point, or the reference clipping on a mesh edge.
PickResult pickPoint(vtkPenumbraShadowState* state, vtkPenumbraSceneHandle* scene, const Point3& point,
                     int polygonId);

/// Umbra (0), penumbra (1), lit (2) per cell of `litMesh` (PolygonId,
/// FaceId), from its face's backprojections: umbra when no light is seen,
/// lit when every light is seen whole (its visible region has only light
/// and horizon vertices), penumbra otherwise; -1 when the face is not found.
/// Cell data `Classification` (Int32) is added to `litMesh`.
void addClassification(vtkPenumbraShadowState* state, vtkPolyData* litMesh);

/// The surface ids listed in voxel `voxel` of the regular grid (the image's
/// cell id), ascending.
std::vector<int> surfacesInVoxel(vtkPenumbraShadowState* state, int voxel);

/// Ids of the live surfaces with a generator on scene object `object`
/// (its vertices or edges, or it as the receiver of a receiver-plane event).
std::vector<int> surfacesOfObject(vtkPenumbraShadowState* state, int object);

/// The discontinuity surfaces drawn as fans: for each visible piece of
/// `surfaces` (vtkPenumbraSurfaceIndex output 0) the triangle from the
/// surface's apex (its light vertex, else its first occluder vertex) to the
/// piece; EEE surfaces (no apex) keep their pieces only. Cell data
/// `SurfaceId`, `EventType`, `LightId` as in `surfaces`.
vtkSmartPointer<vtkPolyData> surfaceFans(vtkPenumbraShadowState* state, vtkPenumbraSceneHandle* scene,
                                         vtkPolyData* surfaces);

/// An EN 12464-1 calculation grid on one polygon with exact values.
struct CalculationGrid {
  bool ok = false;
  std::string error;
  int polygonId = -1;
  int columns = 0, rows = 0;
  double spacing = 0.0, cellWidth = 0.0, cellHeight = 0.0;
  struct Point {
    Point3 position;
    int column = 0, row = 0;
    double value = 0.0;  ///< exact irradiance, W/m^2 (lux for luminance scenes)
  };
  std::vector<Point> points;
  double mean = 0.0, minimum = 0.0, maximum = 0.0, uniformity = 0.0;  ///< Ē, Emin, Emax, U0 = Emin/Ē
};

/// Lays the grid (`spacing` <= 0: EN 12464-1's p = 0.2·5^log10(d)) and
/// evaluates every point exactly.
CalculationGrid calculationGrid(vtkPenumbraShadowState* state, vtkPenumbraSceneHandle* scene, int polygonId,
                                double spacing);

/// The grid as CSV: header `x,y,z,polygon_id,column,row,irradiance`, 17
/// significant digits. False (and `error`) when the file cannot be written.
bool writeGridCsv(const CalculationGrid& grid, const std::string& path, std::string& error);

}  // namespace penumbra::gui
