// PenumbraMeshIO: the contract's lit-mesh and edge files (arrays, types,
// point sharing within a face only) and the rule choosing an edge's shown
// event type.

#include "PenumbraMeshIO.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mesh/ReceiverMesh.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

namespace penumbra {
namespace {

namespace fs = std::filesystem;

/// A scratch folder for this process, removed at exit.
struct ScratchFolder {
  fs::path dir = fs::temp_directory_path() / ("penumbra-meshio-" + std::to_string(::getpid()));
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

fs::path scratch(const std::string& name) {
  static ScratchFolder folder;
  fs::create_directories(folder.dir);
  return folder.dir / name;
}

vtkSmartPointer<vtkPolyData> readBack(const fs::path& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

LitTriangle triangle(int polygon, int face, Vec3 a, Vec3 b, Vec3 c, double e) {
  LitTriangle t;
  t.polygonId = polygon;
  t.frameFaceId = face;
  t.corners = {a, b, c};
  // Per face a function of the point, as exact corner values are.
  for (int k = 0; k < 3; ++k) t.irradiance[k] = e + t.corners[k].x + 10 * t.corners[k].y + 100 * t.corners[k].z;
  return t;
}

TEST(MeshIO, ShownSourceBoundaryWinsElseSmallestType) {
  const EdgeSource boundary = boundarySource();
  const EdgeSource ev2{7, EventType::EvLightEdge, 1};
  const EdgeSource ev1{9, EventType::EvLightVertex, 2};
  const EdgeSource ev1light0{12, EventType::EvLightVertex, 0};
  const EdgeSource contact{3, EventType::Contact, 0};
  EXPECT_EQ(shownSource({boundary, ev1, contact}).type, EventType::PolygonBoundary);
  EXPECT_EQ(shownSource({boundary, ev1, contact}).lightId, -1);
  EXPECT_EQ(shownSource({contact, ev2, ev1}), ev1);
  EXPECT_EQ(shownSource({ev1, ev1light0}), ev1light0);
  EXPECT_EQ(shownSource({contact}), contact);
  EXPECT_THROW(shownSource({}), std::invalid_argument);
}

TEST(MeshIO, LitMeshSharesPointsWithinOneFaceOnly) {
  // Two faces of polygon 0 meeting along x = 1, one face of polygon 1 on the same edge.
  const std::vector<LitTriangle> triangles = {
      triangle(0, 0, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, 1.0),
      triangle(0, 0, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}, 1.0),
      triangle(0, 1, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}, 5.0),
      triangle(1, 2, {1, 0, 0}, {1, 1, 0}, {1, 0, 1}, 7.0),
  };
  const auto polyData = litMeshPolyData(triangles);
  EXPECT_EQ(polyData->GetNumberOfPolys(), 4);
  EXPECT_EQ(polyData->GetNumberOfPoints(), 4 + 3 + 3);  // face 0 shares its diagonal
  const fs::path path = scratch("lit.vtp");
  writeLitMeshVTP(path.string(), triangles);
  const auto back = readBack(path);
  ASSERT_EQ(back->GetNumberOfPolys(), 4);
  EXPECT_EQ(back->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkDataArray* e = back->GetPointData()->GetArray("Irradiance");
  vtkDataArray* polygonIds = back->GetCellData()->GetArray("PolygonId");
  vtkDataArray* faceIds = back->GetCellData()->GetArray("FaceId");
  ASSERT_TRUE(e && polygonIds && faceIds);
  EXPECT_EQ(e->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(polygonIds->GetDataTypeSize(), 8);
  EXPECT_EQ(faceIds->GetDataTypeSize(), 8);
  const std::string text = fileText(path);
  EXPECT_NE(text.find("type=\"Int64\" Name=\"PolygonId\""), std::string::npos);
  EXPECT_NE(text.find("type=\"Int64\" Name=\"FaceId\""), std::string::npos);
  EXPECT_NE(text.find("type=\"Float64\" Name=\"Irradiance\""), std::string::npos);
  EXPECT_NE(text.find("type=\"Float64\" Name=\"Points\""), std::string::npos);
  for (vtkIdType c = 0; c < 4; ++c) {
    EXPECT_EQ(polygonIds->GetTuple1(c), triangles[static_cast<std::size_t>(c)].polygonId);
    EXPECT_EQ(faceIds->GetTuple1(c), triangles[static_cast<std::size_t>(c)].frameFaceId);
    const vtkIdType* ids;
    vtkIdType n;
    back->GetCellPoints(c, n, ids);
    ASSERT_EQ(n, 3);
    for (int k = 0; k < 3; ++k) {
      double p[3];
      back->GetPoint(ids[k], p);
      const Vec3& expected = triangles[static_cast<std::size_t>(c)].corners[static_cast<std::size_t>(k)];
      EXPECT_EQ(Vec3(p[0], p[1], p[2]), expected) << "corner order is kept";
      EXPECT_EQ(e->GetTuple1(ids[k]), triangles[static_cast<std::size_t>(c)].irradiance[static_cast<std::size_t>(k)]);
    }
  }
}

TEST(MeshIO, EdgesFileHasTypesAndLights) {
  std::vector<MeshEdgeRecord> edges(2);
  edges[0] = {{0, 0, 0}, {1, 0, 0}, 3, EventType::PolygonBoundary, -1};
  edges[1] = {{0, 0, 0}, {0.5, 0.5, 0}, 3, EventType::EeeLightEdge, 1};
  const fs::path path = scratch("edges.vtp");
  writeMeshEdgesVTP(path.string(), edges);
  const auto back = readBack(path);
  ASSERT_EQ(back->GetNumberOfLines(), 2);
  EXPECT_EQ(back->GetNumberOfPolys(), 0);
  vtkDataArray* types = back->GetCellData()->GetArray("EventType");
  vtkDataArray* lights = back->GetCellData()->GetArray("LightId");
  ASSERT_TRUE(types && lights);
  EXPECT_EQ(types->GetDataType(), VTK_INT);
  EXPECT_EQ(lights->GetDataType(), VTK_INT);
  EXPECT_EQ(types->GetTuple1(1), 4);
  EXPECT_EQ(lights->GetTuple1(0), -1);
  EXPECT_EQ(lights->GetTuple1(1), 1);
  double p[3];
  back->GetPoint(3, p);
  EXPECT_EQ(p[0], 0.5);
  const std::string text = fileText(path);
  EXPECT_NE(text.find("type=\"Int32\" Name=\"EventType\""), std::string::npos);
  EXPECT_NE(text.find("type=\"Int32\" Name=\"LightId\""), std::string::npos);
}

TEST(MeshIO, MeshEdgeRecordsLiftToWorldWithShownType) {
  ScenePolygon floor;
  floor.id = 4;
  floor.vertices = {{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}};
  floor.normal = {0, 0, 1};
  floor.centroid = {1, 1, 1};
  std::vector<ReceiverMesh> meshes;
  meshes.emplace_back(floor);
  const PlaneChart& chart = meshes[0].chart();
  // A diagonal carried by two surfaces, and one along the outline.
  meshes[0].insertSegment(chart.toChart(Vec3{0, 0, 1}), chart.toChart(Vec3{2, 2, 1}), {0, EventType::Contact, 0});
  meshes[0].insertSegment(chart.toChart(Vec3{0, 0, 1}), chart.toChart(Vec3{2, 2, 1}), {1, EventType::EvLightEdge, 2});
  meshes[0].insertSegment(chart.toChart(Vec3{0, 0, 1}), chart.toChart(Vec3{2, 0, 1}), {2, EventType::EvLightVertex, 0});
  const auto records = meshEdgeRecords(meshes);
  ASSERT_EQ(records.size(), 5u);
  int diagonals = 0;
  for (const MeshEdgeRecord& r : records) {
    EXPECT_EQ(r.polygonId, 4);
    EXPECT_EQ(r.a.z, 1.0);
    EXPECT_EQ(r.b.z, 1.0);
    if (r.a.x != r.a.y || r.b.x != r.b.y) {
      EXPECT_EQ(r.type, EventType::PolygonBoundary);
      EXPECT_EQ(r.lightId, -1);
    } else {
      ++diagonals;
      EXPECT_EQ(r.type, EventType::EvLightEdge);
      EXPECT_EQ(r.lightId, 2);
    }
  }
  EXPECT_EQ(diagonals, 1);
}

TEST(MeshIO, WritingIntoAMissingFolderThrowsNamingThePath) {
  const std::string path = (scratch("") / "no-such-folder" / "frame_0000.vtp").string();
  ::testing::internal::CaptureStderr();
  try {
    writeLitMeshVTP(path, {triangle(0, 0, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0)});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "VTK must print nothing";
}

}  // namespace
}  // namespace penumbra
