#include "SolutionQueries.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <utility>

#include "irradiance/AspectEvaluation.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/ShadowSolution.h"
#include "sampling/SensorGrid.h"
#include "scene/Scene.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPenumbraShadowState.h"

namespace penumbra::gui {
namespace {

Point3 toPoint(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 toVec(const Point3& p) { return {p[0], p[1], p[2]}; }

/// The solved face containing `p` on polygon `polygonId`, nullptr on an
/// edge or a vertex of the mesh (or outside).
const SolvedFace* faceAt(const ShadowSolution& solution, int polygonId, const Vec3& p, int& meshFaceId) {
  const ReceiverMesh& mesh = solution.mesher().mesh(polygonId);
  meshFaceId = mesh.locateFace(mesh.chart().toChart(p));
  if (meshFaceId < 0) return nullptr;
  for (const SolvedFace& face : solution.faces())
    if (face.polygonId == polygonId && face.faceId == meshFaceId) return &face;
  return nullptr;
}

/// Whether a visible region is the whole light (as far as the receiver's
/// horizon lets it be seen): no vertex made by an occluder.
bool wholeLight(const VisibleRegion& region) {
  if (region.loops.size() != 1 || region.loops.front().hole) return false;
  for (const RegionVertexLabel& label : region.loops.front().labels)
    if (label.kind != RegionVertexLabel::Kind::LightVertex && label.kind != RegionVertexLabel::Kind::HorizonVertex)
      return false;
  return true;
}

}  // namespace

PickResult pickPoint(vtkPenumbraShadowState* state, vtkPenumbraSceneHandle* scene, const Point3& point,
                     int polygonId) {
  PickResult result;
  result.point = point;
  result.polygonId = polygonId;
  const ShadowSolution* solution = state != nullptr ? state->GetSolution() : nullptr;
  if (solution == nullptr || scene == nullptr || !scene->HasScene()) {
    result.error = "no solution yet";
    return result;
  }
  const Scene& model = *scene->GetScene();
  const FrameGeometry& frame = solution->frame();
  if (polygonId < 0 || polygonId >= static_cast<int>(frame.polygons.size())) {
    result.error = "not a scene polygon";
    return result;
  }
  const Vec3 p = toVec(point);
  result.irradiance = solution->irradiance(p, polygonId);
  const Vec3& normal = frame.polygons[static_cast<std::size_t>(polygonId)].normal;

  const SolvedFace* face = faceAt(*solution, polygonId, p, result.meshFaceId);
  std::vector<VisibleRegion> regions;
  if (face != nullptr) {
    regions = face->aspects;
    result.fromFaceAspect = true;
  } else {
    ReferenceIrradiance reference(model, frame);
    for (std::size_t l = 0; l < model.lights.size(); ++l)
      regions.push_back(reference.visibleRegion(p, polygonId, static_cast<int>(l)));
  }
  for (std::size_t l = 0; l < regions.size() && l < model.lights.size(); ++l) {
    LightAspect aspect;
    aspect.lightId = static_cast<int>(l);
    for (const Vec3& v : model.lights[l].polygon) aspect.light.push_back(toPoint(v));
    std::vector<std::vector<Vec3>> loops;
    if (result.fromFaceAspect) {
      loops = rebuildAspect(regions[l], model.lights[l], p, normal);
      aspect.irradiance = evaluateAspect(regions[l], model.lights[l], p, normal);
    } else {
      for (const RegionLoop& loop : regions[l].loops) loops.push_back(loop.vertices);
      aspect.irradiance = regions[l].irradiance;
    }
    for (std::size_t k = 0; k < loops.size(); ++k) {
      std::vector<Point3> loop;
      for (const Vec3& v : loops[k]) loop.push_back(toPoint(v));
      aspect.visibleLoops.push_back(std::move(loop));
      aspect.holes.push_back(k < regions[l].loops.size() && regions[l].loops[k].hole);
    }
    result.lights.push_back(std::move(aspect));
  }
  result.ok = true;
  return result;
}

void addClassification(vtkPenumbraShadowState* state, vtkPolyData* litMesh) {
  const ShadowSolution* solution = state != nullptr ? state->GetSolution() : nullptr;
  vtkNew<vtkIntArray> classes;
  classes->SetName("Classification");
  classes->SetNumberOfTuples(litMesh->GetNumberOfCells());
  classes->Fill(-1);
  vtkDataArray* polygonIds = litMesh->GetCellData()->GetArray("PolygonId");
  vtkDataArray* faceIds = litMesh->GetCellData()->GetArray("FaceId");
  if (solution != nullptr && polygonIds != nullptr && faceIds != nullptr) {
    // One location per frame face (FaceId): at its first triangle's centroid.
    std::map<long long, int> classOfFace;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < litMesh->GetNumberOfCells(); ++c) {
      const auto faceId = static_cast<long long>(faceIds->GetTuple1(c));
      auto it = classOfFace.find(faceId);
      if (it == classOfFace.end()) {
        litMesh->GetCellPoints(c, ids);
        Vec3 centroid;
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
          double x[3];
          litMesh->GetPoint(ids->GetId(k), x);
          centroid = centroid + Vec3{x[0], x[1], x[2]};
        }
        centroid = centroid / static_cast<double>(std::max<vtkIdType>(1, ids->GetNumberOfIds()));
        int meshFaceId = -1;
        const SolvedFace* face = faceAt(*solution, static_cast<int>(polygonIds->GetTuple1(c)), centroid, meshFaceId);
        int value = -1;
        if (face != nullptr) {
          bool allDark = true, allWhole = true;
          for (const VisibleRegion& region : face->aspects) {
            if (!region.loops.empty()) allDark = false;
            if (!wholeLight(region)) allWhole = false;
          }
          value = allDark ? 0 : allWhole ? 2 : 1;
        }
        it = classOfFace.emplace(faceId, value).first;
      }
      classes->SetValue(c, it->second);
    }
  }
  litMesh->GetCellData()->AddArray(classes);
}

std::vector<int> surfacesInVoxel(vtkPenumbraShadowState* state, int voxel) {
  const ShadowSolution* solution = state != nullptr ? state->GetSolution() : nullptr;
  if (solution == nullptr) return {};
  const UniformGrid& grid = solution->mesher().grid();
  if (voxel < 0 || voxel >= grid.voxelCount()) return {};
  std::vector<int> ids = grid.surfacesInVoxel(voxel);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<int> surfacesOfObject(vtkPenumbraShadowState* state, int object) {
  const ShadowSolution* solution = state != nullptr ? state->GetSolution() : nullptr;
  if (solution == nullptr) return {};
  std::vector<int> ids;
  for (const DiscontinuitySurface& surface : solution->mesher().surfaces())
    if (!surface.removed && std::binary_search(surface.objects.begin(), surface.objects.end(), object))
      ids.push_back(surface.id);
  return ids;
}

vtkSmartPointer<vtkPolyData> surfaceFans(vtkPenumbraShadowState* state, vtkPenumbraSceneHandle* scene,
                                         vtkPolyData* surfaces) {
  auto fans = vtkSmartPointer<vtkPolyData>::New();
  const ShadowSolution* solution = state != nullptr ? state->GetSolution() : nullptr;
  if (solution == nullptr || scene == nullptr || !scene->HasScene() || surfaces == nullptr) return fans;
  const Scene& model = *scene->GetScene();
  const SceneTopology& topology = solution->mesher().topology();
  vtkCellData* in = surfaces->GetCellData();
  vtkDataArray* lightIds = in->GetArray("LightId");
  vtkDataArray* lightVertex = in->GetArray("LightVertex");
  vtkDataArray* generatorVertices = in->GetArray("GeneratorVertices");
  vtkDataArray* cutPolygon = in->GetArray("CutPolygon");  // LightVertex then names an end of that cut
  if (lightIds == nullptr || lightVertex == nullptr || generatorVertices == nullptr) return fans;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles, lines;
  vtkNew<vtkIdList> ids;
  // Triangles first, then lines: polydata orders polys after lines, so keep
  // two index lists and copy the cell data in the final cell order.
  std::vector<vtkIdType> lineCells, triangleCells;
  for (vtkIdType c = 0; c < surfaces->GetNumberOfCells(); ++c) {
    surfaces->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 2) continue;
    double a[3], b[3];
    surfaces->GetPoint(ids->GetId(0), a);
    surfaces->GetPoint(ids->GetId(1), b);
    const int light = static_cast<int>(lightIds->GetTuple1(c));
    const int vertex = static_cast<int>(lightVertex->GetTuple1(c));
    const int occluderVertex = static_cast<int>(generatorVertices->GetComponent(c, 0));
    bool haveApex = false;
    Vec3 apex;
    const bool onCut = cutPolygon != nullptr && cutPolygon->GetTuple1(c) >= 0;
    if (!onCut && vertex >= 0 && light >= 0 && light < static_cast<int>(model.lights.size()) &&
        vertex < static_cast<int>(model.lights[static_cast<std::size_t>(light)].polygon.size())) {
      apex = model.lights[static_cast<std::size_t>(light)].polygon[static_cast<std::size_t>(vertex)];
      haveApex = true;
    } else if (occluderVertex >= 0 && occluderVertex < topology.vertexCount()) {
      apex = topology.vertices()[static_cast<std::size_t>(occluderVertex)].position;
      haveApex = true;
    }
    const vtkIdType pa = points->InsertNextPoint(a), pb = points->InsertNextPoint(b);
    if (haveApex) {
      const vtkIdType pc = points->InsertNextPoint(apex.x, apex.y, apex.z);
      const vtkIdType tri[3] = {pc, pa, pb};
      triangles->InsertNextCell(3, tri);
      triangleCells.push_back(c);
    } else {
      const vtkIdType line[2] = {pa, pb};
      lines->InsertNextCell(2, line);
      lineCells.push_back(c);
    }
  }
  fans->SetPoints(points);
  fans->SetLines(lines);
  fans->SetPolys(triangles);
  std::vector<vtkIdType> order = lineCells;
  order.insert(order.end(), triangleCells.begin(), triangleCells.end());
  for (const char* name : {"SurfaceId", "EventType", "LightId"}) {
    vtkDataArray* source = in->GetArray(name);
    if (source == nullptr) continue;
    vtkSmartPointer<vtkDataArray> copy = vtkSmartPointer<vtkDataArray>::Take(source->NewInstance());
    copy->SetName(name);
    copy->SetNumberOfComponents(1);
    copy->SetNumberOfTuples(static_cast<vtkIdType>(order.size()));
    for (std::size_t i = 0; i < order.size(); ++i) copy->SetTuple1(static_cast<vtkIdType>(i), source->GetTuple1(order[i]));
    fans->GetCellData()->AddArray(copy);
  }
  return fans;
}

CalculationGrid calculationGrid(vtkPenumbraShadowState* state, vtkPenumbraSceneHandle* scene, int polygonId,
                                double spacing) {
  CalculationGrid out;
  out.polygonId = polygonId;
  const ShadowSolution* solution = state != nullptr ? state->GetSolution() : nullptr;
  if (solution == nullptr || scene == nullptr) {
    out.error = "no solution yet";
    return out;
  }
  const FrameGeometry& frame = solution->frame();
  if (polygonId < 0 || polygonId >= static_cast<int>(frame.polygons.size())) {
    out.error = "polygon " + std::to_string(polygonId) + " is not a scene polygon";
    return out;
  }
  try {
    const SensorGrid grid = layoutSensorGrid(frame.polygons[static_cast<std::size_t>(polygonId)], spacing, 200'000);
    out.columns = grid.columns;
    out.rows = grid.rows;
    out.spacing = grid.spacing;
    out.cellWidth = grid.cellWidth;
    out.cellHeight = grid.cellHeight;
    double sum = 0.0;
    out.minimum = std::numeric_limits<double>::infinity();
    out.maximum = -out.minimum;
    for (const SensorGrid::Point& g : grid.points) {
      CalculationGrid::Point p;
      p.position = toPoint(g.position);
      p.column = g.column;
      p.row = g.row;
      p.value = solution->irradiance(g.position, polygonId);
      sum += p.value;
      out.minimum = std::min(out.minimum, p.value);
      out.maximum = std::max(out.maximum, p.value);
      out.points.push_back(p);
    }
    if (out.points.empty()) {
      out.error = "no grid point falls inside polygon " + std::to_string(polygonId);
      return out;
    }
    out.mean = sum / static_cast<double>(out.points.size());
    out.uniformity = out.mean > 0.0 ? out.minimum / out.mean : 0.0;
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

bool writeGridCsv(const CalculationGrid& grid, const std::string& path, std::string& error) {
  std::ofstream file(path);
  if (!file) {
    error = "cannot write '" + path + "'";
    return false;
  }
  file << "x,y,z,polygon_id,column,row,irradiance\n";
  char line[256];
  for (const CalculationGrid::Point& p : grid.points) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%d,%d,%d,%.17g\n", p.position[0], p.position[1],
                  p.position[2], grid.polygonId, p.column, p.row, p.value);
    file << line;
  }
  file.close();
  if (!file) {
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace penumbra::gui
