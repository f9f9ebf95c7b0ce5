// vtkPenumbraSceneSource: the frame's polygons and lights with their ids,
// the scene handle downstream filters read, a frame change that shares the
// loaded scene, a file change that reloads, refusals reported.

#include "vtkPenumbraSceneSource.h"

#include <gtest/gtest.h>

#include "PenumbraSceneIO.h"
#include "PipelineTestSupport.h"
#include "scene/Scene.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace penumbra {
namespace {

using test::ErrorCatcher;
using test::slabStepsScene;
using test::tinyBoxScene;

/// The polygons output's points of cell `c`.
std::vector<Vec3> cellPoints(vtkPolyData* poly, vtkIdType c) {
  vtkNew<vtkIdList> ids;
  poly->GetCellPoints(c, ids);
  std::vector<Vec3> out;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
    double p[3];
    poly->GetPoint(ids->GetId(i), p);
    out.push_back({p[0], p[1], p[2]});
  }
  return out;
}

void expectFrameGeometry(vtkPolyData* polygons, const Scene& scene, int k) {
  const FrameGeometry frame = scene.frame(k);
  ASSERT_EQ(polygons->GetNumberOfCells(), static_cast<vtkIdType>(frame.polygons.size()));
  vtkDataArray* ids = polygons->GetCellData()->GetArray("PolygonId");
  vtkDataArray* objects = polygons->GetCellData()->GetArray("ObjectId");
  vtkDataArray* dynamic = polygons->GetCellData()->GetArray("Dynamic");
  ASSERT_TRUE(ids && objects && dynamic);
  for (const ScenePolygon& p : frame.polygons) {
    EXPECT_EQ(ids->GetTuple1(p.id), p.id);
    EXPECT_EQ(objects->GetTuple1(p.id), p.objectIndex);
    EXPECT_EQ(dynamic->GetTuple1(p.id), scene.objects[static_cast<std::size_t>(p.objectIndex)].dynamic ? 1 : 0);
    const std::vector<Vec3> points = cellPoints(polygons, p.id);
    ASSERT_EQ(points.size(), p.vertices.size());
    for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i], p.vertices[i]) << "polygon " << p.id;
  }
}

TEST(TestPenumbraSceneSource, PolygonsAndLightsOfTheFrameWithTheirIds) {
  const Scene scene = loadSceneWithVTKMeshes(tinyBoxScene()).scene;
  vtkNew<vtkPenumbraSceneSource> source;
  source->SetFileName(tinyBoxScene().c_str());
  source->UpdateInformation();
  EXPECT_EQ(source->GetNumberOfFrames(), 2);
  source->Update();
  expectFrameGeometry(source->GetPolygonsOutput(), scene, 0);

  vtkPolyData* lights = source->GetLightsOutput();
  ASSERT_EQ(lights->GetNumberOfCells(), 1);
  EXPECT_EQ(lights->GetCellData()->GetArray("LightId")->GetTuple1(0), 0);
  EXPECT_EQ(lights->GetCellData()->GetArray("Radiance")->GetTuple1(0), scene.lights[0].radiance);
  EXPECT_EQ(cellPoints(lights, 0), scene.lights[0].polygon);

  for (vtkPolyData* out : {source->GetPolygonsOutput(), lights}) {
    vtkPenumbraSceneHandle* handle = vtkPenumbraSceneHandle::GetFromData(out);
    ASSERT_NE(handle, nullptr);
    EXPECT_EQ(handle->GetFrame(), 0);
    EXPECT_EQ(handle->GetNumberOfPolygons(), scene.polygonCount());
    EXPECT_EQ(handle->GetNumberOfFrames(), 2);
    EXPECT_DOUBLE_EQ(handle->GetSceneSize(), scene.size);
  }
}

TEST(TestPenumbraSceneSource, FrameChangeMovesTheDynamicObjectsWithoutReloading) {
  const Scene scene = loadSceneWithVTKMeshes(tinyBoxScene()).scene;
  vtkNew<vtkPenumbraSceneSource> source;
  source->SetFileName(tinyBoxScene().c_str());
  source->Update();
  vtkSmartPointer<vtkPenumbraSceneHandle> first = vtkPenumbraSceneHandle::GetFromData(source->GetOutput());
  source->SetFrame(1);
  source->Update();
  expectFrameGeometry(source->GetPolygonsOutput(), scene, 1);
  vtkPenumbraSceneHandle* second = vtkPenumbraSceneHandle::GetFromData(source->GetOutput());
  ASSERT_TRUE(first && second);
  EXPECT_NE(first.Get(), second);
  EXPECT_EQ(second->GetFrame(), 1);
  EXPECT_EQ(first->GetFrame(), 0);  // a handle never changes once handed out
  EXPECT_TRUE(second->IsSameSceneAs(first));
  EXPECT_EQ(source->GetNumberOfLoads(), 1);
}

TEST(TestPenumbraSceneSource, FileChangeReloads) {
  vtkNew<vtkPenumbraSceneSource> source;
  source->SetFileName(tinyBoxScene().c_str());
  source->Update();
  vtkSmartPointer<vtkPenumbraSceneHandle> first = vtkPenumbraSceneHandle::GetFromData(source->GetOutput());
  source->SetFileName(slabStepsScene().c_str());
  source->Update();
  vtkPenumbraSceneHandle* second = vtkPenumbraSceneHandle::GetFromData(source->GetOutput());
  ASSERT_TRUE(first && second);
  EXPECT_FALSE(second->IsSameSceneAs(first));
  EXPECT_EQ(source->GetNumberOfLoads(), 2);
  EXPECT_EQ(source->GetNumberOfFrames(), 3);
  // Back to the first file: read again (one scene is kept, not a cache of all).
  source->SetFileName(tinyBoxScene().c_str());
  source->Update();
  EXPECT_EQ(source->GetNumberOfLoads(), 3);
}

TEST(TestPenumbraSceneSource, RefusalsAreReportedAndLeaveTheOutputsEmpty) {
  vtkNew<vtkPenumbraSceneSource> source;
  ErrorCatcher errors;
  errors.watch(source);
  source->SetFileName((std::string(PENUMBRA_TEST_DATA_DIR) + "/no-such.scene.json").c_str());
  source->Update();
  ASSERT_FALSE(errors.errors.empty());
  EXPECT_NE(errors.errors.front().find("no-such.scene.json"), std::string::npos) << errors.errors.front();
  EXPECT_EQ(source->GetPolygonsOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(vtkPenumbraSceneHandle::GetFromData(source->GetOutput()), nullptr);
  EXPECT_EQ(source->GetNumberOfFrames(), 0);

  errors.errors.clear();
  source->SetFileName(tinyBoxScene().c_str());
  source->SetFrame(2);
  source->Update();
  ASSERT_FALSE(errors.errors.empty());
  EXPECT_NE(errors.errors.front().find("frame 2 out of range"), std::string::npos) << errors.errors.front();
  EXPECT_EQ(source->GetPolygonsOutput()->GetNumberOfCells(), 0);

  errors.errors.clear();
  source->SetFrame(1);
  source->Update();
  EXPECT_TRUE(errors.errors.empty());
  EXPECT_GT(source->GetPolygonsOutput()->GetNumberOfCells(), 0);
}

}  // namespace
}  // namespace penumbra
