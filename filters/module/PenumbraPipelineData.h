#pragma once
// The polydata and image data of the Penumbra pipeline's outputs, built from
// the algorithms/ layer's results: scene polygons and lights of a frame,
// discontinuity surfaces, the voxel grid, motion volumes and modified
// regions of an update. The filters' RequestData call these; the lit mesh
// and its edges come from PenumbraMeshIO.h (the contract's files).

#include "penumbraFiltersModule.h"  // For export macro
#include "vtkSmartPointer.h"

class vtkImageData;
class vtkPolyData;

namespace penumbra {

struct Scene;
struct FrameGeometry;
struct UpdateReport;
class DiscontinuityMesher;
class UniformGrid;

/// Every polygon of `frame` as a polygon cell (points Float64, not shared
/// between polygons), in PolygonId order, with cell data `PolygonId`
/// (Int64), `ObjectId` (Int32, index into scene.objects) and `Dynamic`
/// (Int32, 1 for a dynamic object's polygon), and cell normals `Normals`
/// (Float64, the front side).
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> scenePolygonsPolyData(const Scene& scene,
                                                                          const FrameGeometry& frame);

/// Every light polygon as a polygon cell, with cell data `LightId` (Int32)
/// and `Radiance` (Float64, W·sr⁻¹·m⁻²).
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> lightsPolyData(const Scene& scene);

/// The visible pieces of every live discontinuity surface as line cells, one
/// per piece, with cell data `SurfaceId`, `ReceiverId` (Int64), `EventType`,
/// `LightId`, `Dynamic`, `LightVertex`, `LightEdge` (Int32; -1 when the
/// surface has none) and generator ids `GeneratorVertices` (Int32, 2
/// components) and `GeneratorEdges` (Int32, 3 components), SceneTopology ids
/// padded with -1. Field data `SurfaceCount` (live surfaces, hidden ones
/// included) and `HiddenSurfaceCount` (live surfaces without a visible
/// piece), Int64.
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> surfacesPolyData(const DiscontinuityMesher& mesher);

/// The regular grid as image data: one cell per voxel (dimensions
/// resolution + 1, origin and spacing from the grid's padded bounds), cell
/// data `PolygonCount` and `SurfaceCount` (Int32): the lengths of the
/// voxel's polygon and surface lists.
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkImageData> gridImageData(const UniformGrid& grid);

/// The boundary triangles of every motion volume of `report`, with cell data
/// `LightId`, `Part` (Int32: 0 union, 1 old pose, 2 new pose) and `Volume`
/// (Float64, m³, of the volume the triangle bounds).
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> motionVolumesPolyData(const UpdateReport& report);

/// The modified regions R2d of `report`: one polygon cell per convex piece,
/// with cell data `PolygonId` (Int64, the receiver) and `LightId` (Int32).
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> modifiedRegionsPolyData(const UpdateReport& report);

}  // namespace penumbra
