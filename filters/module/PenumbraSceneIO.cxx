#include "PenumbraSceneIO.h"

#include "PenumbraVTKErrorCapture.h"
#include "vtkPenumbraMeshFileReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <filesystem>
#include <system_error>

#include "scene/SceneError.h"

namespace penumbra {

namespace {

[[noreturn]] void cannotRead(const std::string& path, const std::string& reason) {
  throw SceneError(path + ": cannot read mesh: " + reason);
}

std::vector<std::vector<Vec3>> readMeshPolygons(const std::string& path,
                                                std::vector<std::string>& warnings) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) cannotRead(path, "no such file");

  // Declared first: it must outlive the observers it adds to the reader.
  detail::VTKErrorCapture capture;
  vtkNew<vtkPenumbraMeshFileReader> reader;
  capture.watch(reader);
  capture.watch(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->Update();
  if (capture.hasError() || *reader->GetFailureReason()) {
    std::string reason = reader->GetFailureReason();
    if (reason.empty()) reason = capture.reason();
    cannotRead(path, reason);
  }

  vtkPolyData* mesh = reader->GetOutput();
  vtkPoints* points = mesh->GetPoints();
  vtkCellArray* polys = mesh->GetPolys();
  if (!points || !polys || polys->GetNumberOfCells() == 0) {
    cannotRead(path, mesh->GetNumberOfCells() == 0 ? "the file holds no cells"
                                                   : "the file holds no polygon cells");
  }

  const vtkIdType skippedVertsLines = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  if (skippedVertsLines > 0)
    warnings.push_back(path + ": " + std::to_string(skippedVertsLines) +
                       " vertex/line cells ignored");
  if (mesh->GetNumberOfStrips() > 0)
    warnings.push_back(path + ": " + std::to_string(mesh->GetNumberOfStrips()) +
                       " triangle-strip cells ignored");

  std::vector<std::vector<Vec3>> polygons;
  polygons.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  const vtkIdType pointCount = points->GetNumberOfPoints();
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(size, ids);
    std::vector<Vec3> polygon;
    polygon.reserve(static_cast<std::size_t>(size));
    for (vtkIdType i = 0; i < size; ++i) {
      if (ids[i] < 0 || ids[i] >= pointCount)
        cannotRead(path, "cell " + std::to_string(polygons.size()) +
                             " refers to a point that does not exist");
      double x[3];
      points->GetPoint(ids[i], x);
      polygon.emplace_back(x[0], x[1], x[2]);
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

}  // namespace

MeshFileReader vtkMeshFileReader() { return &readMeshPolygons; }

SceneLoadResult loadSceneWithVTKMeshes(const std::string& path) {
  return loadScene(path, vtkMeshFileReader());
}

}  // namespace penumbra
