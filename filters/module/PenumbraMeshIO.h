#pragma once
// One frame's lit discontinuity mesh and its edges as the contract's VTK XML
// PolyData files (shared/scene-format.md §2: frame_KKKK.vtp and
// frame_KKKK_edges.vtp), and the polydata behind them for viewers.

#include <string>
#include <vector>

#include "events/EventType.h"
#include "geometry/Vec3.h"
#include "meshing/ShadowSolution.h"
#include "penumbraFiltersModule.h"  // For export macro
#include "vtkSmartPointer.h"

class vtkPolyData;

namespace penumbra {

class ReceiverMesh;

/// A discontinuity-mesh edge as the edges file shows it: one event type
/// and light for the edge, whatever number of surfaces produced it.
struct MeshEdgeRecord {
  Vec3 a, b;  ///< world coordinates
  int polygonId = -1;
  EventType type = EventType::PolygonBoundary;
  int lightId = -1;  ///< -1 for PolygonBoundary
};

/// The source an edge with several is shown as: the polygon boundary when
/// it is one of them (the outline stays visible), else the smallest
/// non-zero type (ties: the smallest light id). `sources` must not be empty.
PENUMBRAFILTERS_EXPORT EdgeSource shownSource(const std::vector<EdgeSource>& sources);

/// Every edge of every mesh (ReceiverMesh::edges(), lifted to world
/// coordinates by its chart), in mesh order.
PENUMBRAFILTERS_EXPORT std::vector<MeshEdgeRecord> meshEdgeRecords(const std::vector<ReceiverMesh>& meshes);

/// Triangles with point data `Irradiance` (Float64) and cell data
/// `PolygonId`, `FaceId` (Int64); points Float64, shared only between
/// triangles of one face (so they are never shared between polygons, and a
/// contact edge gets one copy per side). Corner order is kept as given.
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> litMeshPolyData(const std::vector<LitTriangle>& triangles);

/// Line cells, two points each (Float64), with cell data `EventType`,
/// `LightId` (Int32) and `PolygonId` (Int64).
PENUMBRAFILTERS_EXPORT vtkSmartPointer<vtkPolyData> meshEdgesPolyData(const std::vector<MeshEdgeRecord>& edges);

/// vtkXMLPolyDataWriter, appended raw binary. Throws std::runtime_error
/// naming `path` when the file cannot be written; VTK prints nothing.
PENUMBRAFILTERS_EXPORT void writePolyDataVTP(const std::string& path, vtkPolyData* polyData);

/// writePolyDataVTP(path, litMeshPolyData(triangles)).
PENUMBRAFILTERS_EXPORT void writeLitMeshVTP(const std::string& path, const std::vector<LitTriangle>& triangles);

/// writePolyDataVTP(path, meshEdgesPolyData(edges)).
PENUMBRAFILTERS_EXPORT void writeMeshEdgesVTP(const std::string& path, const std::vector<MeshEdgeRecord>& edges);

}  // namespace penumbra
