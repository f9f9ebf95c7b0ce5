// Writes the small files the penumbra-render tests draw, into the folder
// given as the only argument (created when missing):
//   mesh.vtp         a 2 x 2 m floor (PolygonId 0, facing +z, 8 triangles,
//                    irradiance rising towards +x), a wall at y = 2 (1,
//                    facing -y) and a ceiling at z = 1 (2, facing -z);
//   edges.vtp        the floor's and the ceiling's boundaries (EventType 0)
//                    and one line of every event type 1..6 on the floor;
//   no-irradiance.vtp the same mesh without its Irradiance array;
//   truncated.vtp    the first 300 bytes of mesh.vtp;
//   scene.json       one light under the ceiling (only its polygon is read).
// The layout follows shared/scene-format.md §2.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace {

using Point = std::array<double, 3>;

bool write(vtkPolyData* data, const std::string& path) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  if (writer->Write() == 1) return true;
  std::cerr << "error: cannot write '" << path << "'\n";
  return false;
}

/// Irradiance of the test field: rising with x on the floor, with a
/// ripple so that the picture holds many colours.
double irradiance(const Point& p) {
  return 20.0 + 60.0 * p[0] + 10.0 * std::sin(3.0 * p[1]) + 5.0 * p[2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make-render-fixture FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    std::cerr << "error: cannot create '" << folder << "': " << ec.message() << '\n';
    return 1;
  }

  // --- The mesh: points not shared between polygons (as the contract says).
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkDoubleArray> pointIrradiance;
  pointIrradiance->SetName("Irradiance");
  vtkNew<vtkTypeInt64Array> polygonId, faceId;
  polygonId->SetName("PolygonId");
  faceId->SetName("FaceId");
  auto addPoint = [&](const Point& p) {
    pointIrradiance->InsertNextValue(irradiance(p));
    return points->InsertNextPoint(p.data());
  };
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c, long long polygon, long long face) {
    const vtkIdType ids[3] = {a, b, c};
    triangles->InsertNextCell(3, ids);
    polygonId->InsertNextValue(polygon);
    faceId->InsertNextValue(face);
  };
  // Floor: a 3 x 3 grid of points, 8 triangles, counter-clockwise from +z.
  vtkIdType grid[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) grid[i][j] = addPoint({1.0 * i, 1.0 * j, 0.0});
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      addTriangle(grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], 0, 2 * i + j);
      addTriangle(grid[i][j], grid[i + 1][j + 1], grid[i][j + 1], 0, 2 * i + j);
    }
  // Wall y = 2, facing -y.
  const vtkIdType w0 = addPoint({0, 2, 0}), w1 = addPoint({2, 2, 0}), w2 = addPoint({2, 2, 1}),
                  w3 = addPoint({0, 2, 1});
  addTriangle(w0, w1, w2, 1, 4);
  addTriangle(w0, w2, w3, 1, 4);
  // Ceiling z = 1, facing -z.
  const vtkIdType c0 = addPoint({0, 0, 1}), c1 = addPoint({2, 0, 1}), c2 = addPoint({2, 2, 1}),
                  c3 = addPoint({0, 2, 1});
  addTriangle(c0, c2, c1, 2, 5);
  addTriangle(c0, c3, c2, 2, 5);

  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  mesh->GetPointData()->AddArray(pointIrradiance);
  mesh->GetCellData()->AddArray(polygonId);
  mesh->GetCellData()->AddArray(faceId);
  if (!write(mesh, folder + "/mesh.vtp")) return 1;

  {
    std::ifstream whole(folder + "/mesh.vtp", std::ios::binary);
    std::string head(300, '\0');
    whole.read(head.data(), static_cast<std::streamsize>(head.size()));
    std::ofstream truncated(folder + "/truncated.vtp", std::ios::binary);
    truncated.write(head.data(), whole.gcount());
    if (!truncated) {
      std::cerr << "error: cannot write '" << folder << "/truncated.vtp'\n";
      return 1;
    }
  }

  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(mesh);
  bare->GetPointData()->RemoveArray("Irradiance");
  if (!write(bare, folder + "/no-irradiance.vtp")) return 1;

  // --- The edges.
  vtkNew<vtkPoints> edgePoints;
  edgePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> eventType, lightId;
  eventType->SetName("EventType");
  lightId->SetName("LightId");
  auto addLine = [&](const Point& a, const Point& b, int type) {
    const vtkIdType ids[2] = {edgePoints->InsertNextPoint(a.data()),
                              edgePoints->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
    eventType->InsertNextValue(type);
    lightId->InsertNextValue(type == 0 ? -1 : 0);
  };
  const Point floor[4] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  const Point ceiling[4] = {{0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1}};
  for (int k = 0; k < 4; ++k) {
    addLine(floor[k], floor[(k + 1) % 4], 0);
    addLine(ceiling[k], ceiling[(k + 1) % 4], 0);
  }
  for (int type = 1; type <= 6; ++type) {
    const double x = 0.25 * type;
    addLine({x, 0.1, 0}, {x + 0.2, 1.9, 0}, type);
  }
  addLine({0.5, 0.5, 1}, {1.5, 1.5, 1}, 6);  // on the ceiling: hidden from above
  vtkNew<vtkPolyData> edges;
  edges->SetPoints(edgePoints);
  edges->SetLines(lines);
  edges->GetCellData()->AddArray(eventType);
  edges->GetCellData()->AddArray(lightId);
  if (!write(edges, folder + "/edges.vtp")) return 1;

  std::ofstream scene(folder + "/scene.json");
  scene << R"({"format": "penumbra-scene/1", "name": "render-fixture",
  "lights": [{"name": "panel", "polygon": [[0.7, 0.7, 0.99], [1.3, 0.7, 0.99], [1.3, 1.3, 0.99], [0.7, 1.3, 0.99]], "radiance": 100}],
  "objects": []}
)";
  if (!scene) {
    std::cerr << "error: cannot write '" << folder << "/scene.json'\n";
    return 1;
  }
  return 0;
}
