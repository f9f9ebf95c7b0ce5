#include "PenumbraMeshIO.h"

#include "PenumbraVTKErrorCapture.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt64Array.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "mesh/ReceiverMesh.h"

namespace penumbra {

namespace {

/// A corner of one face, by its exact double coordinates.
struct CornerKey {
  int face;
  double x, y, z;
  bool operator==(const CornerKey& o) const { return face == o.face && x == o.x && y == o.y && z == o.z; }
};

struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    std::size_t h = std::hash<int>()(k.face);
    for (double d : {k.x, k.y, k.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h = h * 0x9E3779B97F4A7C15ull ^ std::hash<std::uint64_t>()(bits);
    }
    return h;
  }
};

}  // namespace

EdgeSource shownSource(const std::vector<EdgeSource>& sources) {
  if (sources.empty()) throw std::invalid_argument("shownSource: an edge without sources");
  const EdgeSource* best = nullptr;
  for (const EdgeSource& s : sources) {
    if (s.type == EventType::PolygonBoundary) return boundarySource();
    if (!best || s.type < best->type || (s.type == best->type && s.lightId < best->lightId)) best = &s;
  }
  return *best;
}

std::vector<MeshEdgeRecord> meshEdgeRecords(const std::vector<ReceiverMesh>& meshes) {
  std::vector<MeshEdgeRecord> records;
  for (const ReceiverMesh& mesh : meshes)
    for (const MeshEdge& edge : mesh.edges()) {
      const EdgeSource shown = shownSource(edge.sources);
      MeshEdgeRecord r;
      r.a = toVec3(mesh.chart().lift(edge.a));
      r.b = toVec3(mesh.chart().lift(edge.b));
      r.polygonId = mesh.polygonId();
      r.type = shown.type;
      r.lightId = shown.type == EventType::PolygonBoundary ? -1 : shown.lightId;
      records.push_back(r);
    }
  return records;
}

vtkSmartPointer<vtkPolyData> litMeshPolyData(const std::vector<LitTriangle>& triangles) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> irradiance;
  irradiance->SetName("Irradiance");
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(triangles.size()), 3 * static_cast<vtkIdType>(triangles.size()));
  vtkNew<vtkTypeInt64Array> polygonIds;
  polygonIds->SetName("PolygonId");
  polygonIds->SetNumberOfValues(static_cast<vtkIdType>(triangles.size()));
  vtkNew<vtkTypeInt64Array> faceIds;
  faceIds->SetName("FaceId");
  faceIds->SetNumberOfValues(static_cast<vtkIdType>(triangles.size()));

  std::unordered_map<CornerKey, vtkIdType, CornerKeyHash> index;
  vtkIdType cell = 0;
  for (const LitTriangle& t : triangles) {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = t.corners[k];
      const auto [it, inserted] = index.try_emplace(CornerKey{t.frameFaceId, p.x, p.y, p.z}, 0);
      if (inserted) {
        it->second = points->InsertNextPoint(p.x, p.y, p.z);
        irradiance->InsertNextValue(t.irradiance[k]);
      }
      ids[k] = it->second;
    }
    cells->InsertNextCell(3, ids);
    polygonIds->SetValue(cell, t.polygonId);
    faceIds->SetValue(cell, t.frameFaceId);
    ++cell;
  }

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(cells);
  polyData->GetPointData()->AddArray(irradiance);
  polyData->GetPointData()->SetActiveScalars("Irradiance");
  polyData->GetCellData()->AddArray(polygonIds);
  polyData->GetCellData()->AddArray(faceIds);
  return polyData;
}

vtkSmartPointer<vtkPolyData> meshEdgesPolyData(const std::vector<MeshEdgeRecord>& edges) {
  const auto n = static_cast<vtkIdType>(edges.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * n);
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(n, 2 * n);
  vtkNew<vtkIntArray> types;
  types->SetName("EventType");
  types->SetNumberOfValues(n);
  vtkNew<vtkIntArray> lights;
  lights->SetName("LightId");
  lights->SetNumberOfValues(n);
  vtkNew<vtkTypeInt64Array> polygonIds;
  polygonIds->SetName("PolygonId");
  polygonIds->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const MeshEdgeRecord& e = edges[static_cast<std::size_t>(i)];
    points->SetPoint(2 * i, e.a.x, e.a.y, e.a.z);
    points->SetPoint(2 * i + 1, e.b.x, e.b.y, e.b.z);
    const vtkIdType ids[2] = {2 * i, 2 * i + 1};
    lines->InsertNextCell(2, ids);
    types->SetValue(i, static_cast<int>(e.type));
    lights->SetValue(i, e.lightId);
    polygonIds->SetValue(i, e.polygonId);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  polyData->GetCellData()->AddArray(types);
  polyData->GetCellData()->AddArray(lights);
  polyData->GetCellData()->AddArray(polygonIds);
  polyData->GetCellData()->SetActiveScalars("EventType");
  return polyData;
}

void writePolyDataVTP(const std::string& path, vtkPolyData* polyData) {
  detail::VTKErrorCapture capture;
  vtkNew<vtkXMLPolyDataWriter> writer;
  capture.watch(writer);
  capture.watch(writer->GetExecutive());
  writer->SetFileName(path.c_str());
  writer->SetInputData(polyData);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary: half the size of base64
  writer->SetHeaderTypeToUInt64();  // blocks over 4 GiB stay readable
  // zlib's fastest level: a 2.4-million-triangle frame of clutter-10000-one-light
  // writes in 1.60 s instead of 3.78 s (VTK's default, 5), 3.7 % larger.
  writer->SetCompressionLevel(1);
  const int ok = writer->Write();
  if (!ok || capture.hasError() || writer->GetErrorCode() != vtkErrorCode::NoError) {
    std::string reason = capture.reason();
    if (reason.empty()) reason = vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
    throw std::runtime_error(path + ": cannot write VTK PolyData: " + reason);
  }
}

void writeLitMeshVTP(const std::string& path, const std::vector<LitTriangle>& triangles) {
  writePolyDataVTP(path, litMeshPolyData(triangles));
}

void writeMeshEdgesVTP(const std::string& path, const std::vector<MeshEdgeRecord>& edges) {
  writePolyDataVTP(path, meshEdgesPolyData(edges));
}

}  // namespace penumbra
