#include "SurfaceSelection.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPointData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace penumbra::render {
namespace {

/// A poly data sharing the points and point data of `data`, holding the cells
/// of one kind (`cells`, whose first cell has id `firstId` in `data`: cell
/// data runs over verts, lines, polys, strips) that `keep` accepts, with
/// their cell data.
template <class Keep>
vtkSmartPointer<vtkPolyData> copyCells(vtkPolyData* data, vtkCellArray* cells, vtkIdType firstId,
                                       bool lines, Keep keep) {
  vtkNew<vtkCellArray> kept;
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(data->GetPoints());
  result->GetPointData()->ShallowCopy(data->GetPointData());
  result->GetCellData()->CopyAllocate(data->GetCellData(), cells->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  vtkIdType next = 0;
  for (vtkIdType i = 0; i < cells->GetNumberOfCells(); ++i) {
    if (!keep(i)) continue;
    cells->GetCellAtId(i, ids);
    kept->InsertNextCell(ids);
    result->GetCellData()->CopyData(data->GetCellData(), firstId + i, next++);
  }
  if (lines)
    result->SetLines(kept);
  else
    result->SetPolys(kept);
  result->GetCellData()->Squeeze();
  return result;
}

}  // namespace

std::vector<long long> polygonOfEachTriangle(vtkPolyData* mesh) {
  const vtkIdType count = mesh->GetPolys()->GetNumberOfCells();
  const vtkIdType firstId = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  vtkDataArray* polygonId = mesh->GetCellData()->GetArray("PolygonId");
  std::vector<long long> result(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
    result[static_cast<std::size_t>(i)] =
        polygonId != nullptr ? static_cast<long long>(polygonId->GetTuple1(firstId + i)) : i;
  return result;
}

vtkSmartPointer<vtkPolyData> keepTriangles(vtkPolyData* mesh, const std::vector<bool>& keep) {
  return copyCells(mesh, mesh->GetPolys(), mesh->GetNumberOfVerts() + mesh->GetNumberOfLines(),
                   false, [&](vtkIdType i) { return keep[static_cast<std::size_t>(i)]; });
}

std::vector<bool> trianglesFacingCamera(vtkPolyData* mesh,
                                        const std::vector<long long>& polygonOfTriangle,
                                        const CameraPose& camera) {
  struct Plane {
    Vec3 area{0, 0, 0};  // sum of the triangles' area vectors (Newell)
    Vec3 point{0, 0, 0};
  };
  std::unordered_map<long long, Plane> planes;
  vtkCellArray* polys = mesh->GetPolys();
  vtkPoints* points = mesh->GetPoints();
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < polys->GetNumberOfCells(); ++i) {
    polys->GetCellAtId(i, ids);
    if (ids->GetNumberOfIds() < 3) continue;
    Plane& plane = planes[polygonOfTriangle[static_cast<std::size_t>(i)]];
    double first[3];
    points->GetPoint(ids->GetId(0), first);
    std::copy(first, first + 3, plane.point.begin());
    // Newell's area vector of the cell, relative to its first vertex.
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k) {
      double a[3], b[3];
      points->GetPoint(ids->GetId(k), a);
      points->GetPoint(ids->GetId(k + 1), b);
      for (int c = 0; c < 3; ++c) {
        a[c] -= first[c];
        b[c] -= first[c];
      }
      plane.area[0] += 0.5 * (a[1] * b[2] - a[2] * b[1]);
      plane.area[1] += 0.5 * (a[2] * b[0] - a[0] * b[2]);
      plane.area[2] += 0.5 * (a[0] * b[1] - a[1] * b[0]);
    }
  }

  const Vec3 forward = camera.direction();
  std::unordered_map<long long, bool> facing;
  for (const auto& [polygon, plane] : planes) {
    const double areaLength = std::sqrt(plane.area[0] * plane.area[0] +
                                        plane.area[1] * plane.area[1] +
                                        plane.area[2] * plane.area[2]);
    if (areaLength == 0.0) {
      facing[polygon] = false;
      continue;
    }
    Vec3 towardsCamera;
    if (camera.parallel) {
      towardsCamera = {-forward[0], -forward[1], -forward[2]};
    } else {
      towardsCamera = {camera.position[0] - plane.point[0], camera.position[1] - plane.point[1],
                       camera.position[2] - plane.point[2]};
      const double length = std::sqrt(towardsCamera[0] * towardsCamera[0] +
                                      towardsCamera[1] * towardsCamera[1] +
                                      towardsCamera[2] * towardsCamera[2]);
      for (double& c : towardsCamera) c /= std::max(length, std::numeric_limits<double>::min());
    }
    const double cosine = (plane.area[0] * towardsCamera[0] + plane.area[1] * towardsCamera[1] +
                           plane.area[2] * towardsCamera[2]) /
                          areaLength;
    // A polygon seen edge-on (a wall from the top) shows nothing: hidden.
    facing[polygon] = cosine > 1e-6;
  }

  std::vector<bool> result(polygonOfTriangle.size());
  for (std::size_t i = 0; i < polygonOfTriangle.size(); ++i) {
    const auto found = facing.find(polygonOfTriangle[i]);
    result[i] = found != facing.end() && found->second;
  }
  return result;
}

Bounds usedPointBounds(vtkPolyData* data) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Bounds bounds{inf, -inf, inf, -inf, inf, -inf};
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : {data->GetVerts(), data->GetLines(), data->GetPolys(),
                              data->GetStrips()}) {
    for (vtkIdType i = 0; i < cells->GetNumberOfCells(); ++i) {
      cells->GetCellAtId(i, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
        double p[3];
        data->GetPoints()->GetPoint(ids->GetId(k), p);
        for (int c = 0; c < 3; ++c) {
          bounds[2 * c] = std::min(bounds[2 * c], p[c]);
          bounds[2 * c + 1] = std::max(bounds[2 * c + 1], p[c]);
        }
      }
    }
  }
  return bounds;
}

vtkSmartPointer<vtkPolyData> edgesOnSurface(vtkPolyData* edges, vtkPolyData* surface,
                                            double tolerance) {
  if (surface->GetNumberOfCells() == 0 || edges->GetNumberOfLines() == 0)
    return copyCells(edges, edges->GetLines(), edges->GetNumberOfVerts(), true,
                     [](vtkIdType) { return false; });
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  vtkCellArray* lines = edges->GetLines();
  vtkNew<vtkIdList> ids;
  const double tolerance2 = tolerance * tolerance;
  return copyCells(edges, lines, edges->GetNumberOfVerts(), true, [&](vtkIdType i) {
    lines->GetCellAtId(i, ids);
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
      double a[3], b[3], middle[3], closest[3], distance2 = 0.0;
      edges->GetPoints()->GetPoint(ids->GetId(k), a);
      edges->GetPoints()->GetPoint(ids->GetId(k + 1), b);
      for (int c = 0; c < 3; ++c) middle[c] = 0.5 * (a[c] + b[c]);
      vtkIdType cellId = -1;
      int subId = 0;
      locator->FindClosestPoint(middle, closest, cellId, subId, distance2);
      if (cellId >= 0 && distance2 <= tolerance2) return true;
    }
    return false;
  });
}

vtkSmartPointer<vtkPolyData> edgesOfTypes(vtkPolyData* edges, int first, int last) {
  vtkDataArray* eventType = edges->GetCellData()->GetArray("EventType");
  const vtkIdType firstId = edges->GetNumberOfVerts();
  return copyCells(edges, edges->GetLines(), firstId, true, [&](vtkIdType i) {
    if (eventType == nullptr) return false;
    const int type = static_cast<int>(eventType->GetTuple1(firstId + i));
    return type >= first && type <= last;
  });
}

}  // namespace penumbra::render
