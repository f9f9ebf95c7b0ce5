#include "PenumbraPipelineData.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "grid/UniformGrid.h"
#include "meshing/DiscontinuityMesher.h"
#include "meshing/UpdateReport.h"
#include "scene/Scene.h"

namespace penumbra {

namespace {

vtkNew<vtkIntArray> intArray(const char* name, int components = 1) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

vtkNew<vtkTypeInt64Array> int64Array(const char* name) {
  vtkNew<vtkTypeInt64Array> a;
  a->SetName(name);
  return a;
}

vtkNew<vtkPoints> doublePoints() {
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  return p;
}

/// Appends `loop` as one polygon cell with its own points.
void insertPolygon(vtkPoints* points, vtkCellArray* cells, const std::vector<Vec3>& loop) {
  std::vector<vtkIdType> ids;
  ids.reserve(loop.size());
  for (const Vec3& v : loop) ids.push_back(points->InsertNextPoint(v.x, v.y, v.z));
  cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
}

void addCount(vtkFieldData* fd, const char* name, long long value) {
  auto a = int64Array(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

}  // namespace

vtkSmartPointer<vtkPolyData> scenePolygonsPolyData(const Scene& scene, const FrameGeometry& frame) {
  auto points = doublePoints();
  vtkNew<vtkCellArray> polys;
  auto polygonIds = int64Array("PolygonId");
  auto objectIds = intArray("ObjectId");
  auto dynamic = intArray("Dynamic");
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (const ScenePolygon& p : frame.polygons) {
    insertPolygon(points, polys, p.vertices);
    polygonIds->InsertNextValue(p.id);
    objectIds->InsertNextValue(p.objectIndex);
    dynamic->InsertNextValue(scene.objects[static_cast<std::size_t>(p.objectIndex)].dynamic ? 1 : 0);
    normals->InsertNextTuple3(p.normal.x, p.normal.y, p.normal.z);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(polygonIds);
  out->GetCellData()->AddArray(objectIds);
  out->GetCellData()->AddArray(dynamic);
  out->GetCellData()->SetNormals(normals);
  return out;
}

vtkSmartPointer<vtkPolyData> lightsPolyData(const Scene& scene) {
  auto points = doublePoints();
  vtkNew<vtkCellArray> polys;
  auto lightIds = intArray("LightId");
  vtkNew<vtkDoubleArray> radiance;
  radiance->SetName("Radiance");
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    insertPolygon(points, polys, scene.lights[l].polygon);
    lightIds->InsertNextValue(static_cast<int>(l));
    radiance->InsertNextValue(scene.lights[l].radiance);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(lightIds);
  out->GetCellData()->AddArray(radiance);
  return out;
}

vtkSmartPointer<vtkPolyData> surfacesPolyData(const DiscontinuityMesher& mesher) {
  auto points = doublePoints();
  vtkNew<vtkCellArray> lines;
  auto surfaceIds = int64Array("SurfaceId");
  auto receiverIds = int64Array("ReceiverId");
  auto types = intArray("EventType");
  auto lightIds = intArray("LightId");
  auto dynamic = intArray("Dynamic");
  auto lightVertex = intArray("LightVertex");
  auto lightEdge = intArray("LightEdge");
  // A polygon whose cut of the light stands for the light edge or, with
  // LightVertex 0 or 1, whose cut's end stands for a light vertex; -1: none.
  auto cutPolygon = intArray("CutPolygon");
  auto vertices = intArray("GeneratorVertices", 2);
  auto edges = intArray("GeneratorEdges", 3);
  long long live = 0, hidden = 0;
  for (const DiscontinuitySurface& s : mesher.surfaces()) {
    if (s.removed) continue;
    ++live;
    if (s.pieces.empty()) ++hidden;
    int v[2] = {-1, -1}, e[3] = {-1, -1, -1};
    // Surfaces have at most two occluder vertices and three occluder edges
    // (EEE); a longer list would be shown cut.
    std::copy_n(s.generators.vertices.begin(), std::min<std::size_t>(2, s.generators.vertices.size()), v);
    std::copy_n(s.generators.edges.begin(), std::min<std::size_t>(3, s.generators.edges.size()), e);
    for (const ReceiverPiece& piece : s.pieces) {
      const Vec3 a = toVec3(piece.a), b = toVec3(piece.b);
      const vtkIdType ids[2] = {points->InsertNextPoint(a.x, a.y, a.z), points->InsertNextPoint(b.x, b.y, b.z)};
      lines->InsertNextCell(2, ids);
      surfaceIds->InsertNextValue(s.id);
      receiverIds->InsertNextValue(piece.receiverId);
      types->InsertNextValue(static_cast<int>(s.type));
      lightIds->InsertNextValue(s.lightId);
      dynamic->InsertNextValue(s.dynamic ? 1 : 0);
      lightVertex->InsertNextValue(s.generators.lightVertex);
      lightEdge->InsertNextValue(s.generators.lightEdge);
      cutPolygon->InsertNextValue(s.generators.cutPolygon);
      vertices->InsertNextTypedTuple(v);
      edges->InsertNextTypedTuple(e);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetLines(lines);
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{surfaceIds, receiverIds, types, lightIds, dynamic,
                                                              lightVertex, lightEdge, cutPolygon, vertices, edges})
    out->GetCellData()->AddArray(a);
  out->GetCellData()->SetActiveScalars("EventType");
  addCount(out->GetFieldData(), "SurfaceCount", live);
  addCount(out->GetFieldData(), "HiddenSurfaceCount", hidden);
  return out;
}

vtkSmartPointer<vtkImageData> gridImageData(const UniformGrid& grid) {
  const std::array<int, 3> n = grid.resolution();
  const Box3& b = grid.bounds();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, n[0], 0, n[1], 0, n[2]);
  image->SetOrigin(b.lo.x, b.lo.y, b.lo.z);
  image->SetSpacing((b.hi.x - b.lo.x) / n[0], (b.hi.y - b.lo.y) / n[1], (b.hi.z - b.lo.z) / n[2]);
  auto polygons = intArray("PolygonCount");
  auto surfaces = intArray("SurfaceCount");
  polygons->SetNumberOfValues(grid.voxelCount());
  surfaces->SetNumberOfValues(grid.voxelCount());
  // Image cells run x fastest, then y, then z: UniformGrid::voxelIndex order.
  for (int voxel = 0; voxel < grid.voxelCount(); ++voxel) {
    polygons->SetValue(voxel, static_cast<int>(grid.polygonsInVoxel(voxel).size()));
    surfaces->SetValue(voxel, static_cast<int>(grid.surfacesInVoxel(voxel).size()));
  }
  image->GetCellData()->AddArray(polygons);
  image->GetCellData()->AddArray(surfaces);
  image->GetCellData()->SetActiveScalars("SurfaceCount");
  return image;
}

vtkSmartPointer<vtkPolyData> motionVolumesPolyData(const UpdateReport& report) {
  auto points = doublePoints();
  vtkNew<vtkCellArray> polys;
  auto lightIds = intArray("LightId");
  auto parts = intArray("Part");
  vtkNew<vtkDoubleArray> volumes;
  volumes->SetName("Volume");
  for (const MotionVolume& mv : report.motionVolumes)
    for (const auto& t : mv.boundary) {
      insertPolygon(points, polys, {t[0], t[1], t[2]});
      lightIds->InsertNextValue(mv.lightId);
      parts->InsertNextValue(mv.part);
      volumes->InsertNextValue(mv.volume);
    }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(lightIds);
  out->GetCellData()->AddArray(parts);
  out->GetCellData()->AddArray(volumes);
  return out;
}

vtkSmartPointer<vtkPolyData> modifiedRegionsPolyData(const UpdateReport& report) {
  auto points = doublePoints();
  vtkNew<vtkCellArray> polys;
  auto polygonIds = int64Array("PolygonId");
  auto lightIds = intArray("LightId");
  for (const ModifiedRegion& region : report.modifiedRegions)
    for (const std::vector<Vec3>& piece : region.pieces) {
      if (piece.size() < 3) continue;
      insertPolygon(points, polys, piece);
      polygonIds->InsertNextValue(region.polygonId);
      lightIds->InsertNextValue(region.lightId);
    }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  out->GetCellData()->AddArray(polygonIds);
  out->GetCellData()->AddArray(lightIds);
  return out;
}

}  // namespace penumbra
