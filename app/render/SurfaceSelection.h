#pragma once
// Which triangles and edges a picture shows.
//
// A polygon is shown when its front side (the lit side, the only one the
// mesh carries irradiance for) faces the camera, and, given --polygons, it is
// one of those: from a high corner that hides the ceiling and the two near
// walls of a room, so the floor, the desk and the far walls are seen from
// above; from the top, it hides the ceiling and every vertical wall (seen
// edge-on). An edge is shown when it lies on a shown triangle (an edge on the
// boundary between a shown and a hidden polygon stays).

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <vector>

#include "CameraFraming.h"

namespace penumbra::render {

/// The polygon of each polygon cell of `mesh`, in cell order: its
/// `PolygonId`, or without that array each triangle on its own (its index).
std::vector<long long> polygonOfEachTriangle(vtkPolyData* mesh);

/// A copy of `mesh` (same points and point data) holding the polygon cells
/// `keep` says yes to, with their cell data.
vtkSmartPointer<vtkPolyData> keepTriangles(vtkPolyData* mesh, const std::vector<bool>& keep);

/// Whether each triangle's polygon shows its front side to `camera`. A
/// polygon's normal is the sum of its triangles' area vectors.
std::vector<bool> trianglesFacingCamera(vtkPolyData* mesh,
                                        const std::vector<long long>& polygonOfTriangle,
                                        const CameraPose& camera);

/// The bounding box of the points that the cells of `data` use (unused
/// points do not count). Requires at least one cell.
Bounds usedPointBounds(vtkPolyData* data);

/// The line cells of `edges` lying on the triangles of `surface`: the middle
/// of one of their segments is within `tolerance` of a triangle.
vtkSmartPointer<vtkPolyData> edgesOnSurface(vtkPolyData* edges, vtkPolyData* surface,
                                            double tolerance);

/// The line cells of `edges` whose EventType is in [first, last], with their
/// cell data.
vtkSmartPointer<vtkPolyData> edgesOfTypes(vtkPolyData* edges, int first, int last);

}  // namespace penumbra::render
