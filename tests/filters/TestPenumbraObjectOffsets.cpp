// vtkPenumbraSceneSource::SetObjectOffset: a dynamic object moved off its
// pose (an interactive nudge) re-executes the pipeline, keeps the loaded
// scene, goes through the incremental update, and gives the mesh a solution
// built from scratch gives for the same geometry; static and unknown objects
// are refused.

#include "vtkPenumbraSceneSource.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "PenumbraMeshIO.h"
#include "PipelineTestSupport.h"
#include "meshing/ShadowSolution.h"
#include "meshing/UpdateReport.h"
#include "scene/Scene.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPenumbraShadowState.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTriangle.h"

namespace penumbra {
namespace {

constexpr int kSlab = 1;  // slab-steps: object 0 the floor (static), 1 the slab

std::map<int, double> areaByPolygon(vtkPolyData* mesh) {
  std::map<int, double> out;
  vtkDataArray* ids = mesh->GetCellData()->GetArray("PolygonId");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
    double a[3], b[3], d[3];
    vtkIdType n;
    const vtkIdType* pts;
    mesh->GetCellPoints(c, n, pts);
    mesh->GetPoint(pts[0], a);
    mesh->GetPoint(pts[1], b);
    mesh->GetPoint(pts[2], d);
    out[static_cast<int>(ids->GetTuple1(c))] += vtkTriangle::TriangleArea(a, b, d);
  }
  return out;
}

std::map<int, int> edgesByType(vtkPolyData* edges) {
  std::map<int, int> out;
  vtkDataArray* types = edges->GetCellData()->GetArray("EventType");
  for (vtkIdType c = 0; c < edges->GetNumberOfCells(); ++c) ++out[static_cast<int>(types->GetTuple1(c))];
  return out;
}

/// The pipeline's mesh and edges equal those of a solution built from
/// scratch for the geometry the source produced (up to face ids).
void expectEqualsFromScratch(test::Pipeline& p, const std::string& what) {
  vtkPenumbraSceneHandle* handle = vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput());
  ASSERT_NE(handle, nullptr) << what;
  const ShadowSolution scratch(*handle->GetScene(), *handle->GetFrameGeometry());
  vtkSmartPointer<vtkPolyData> mesh = litMeshPolyData(scratch.litTriangles());
  vtkSmartPointer<vtkPolyData> edges = meshEdgesPolyData(meshEdgeRecords(scratch.mesher().meshes()));
  vtkPolyData* got = p.update->GetMeshOutput();
  EXPECT_EQ(got->GetNumberOfCells(), mesh->GetNumberOfCells()) << what;
  EXPECT_EQ(got->GetNumberOfPoints(), mesh->GetNumberOfPoints()) << what;
  const auto gotArea = areaByPolygon(got), wantArea = areaByPolygon(mesh);
  ASSERT_EQ(gotArea.size(), wantArea.size()) << what;
  for (const auto& [id, area] : wantArea) EXPECT_NEAR(gotArea.at(id), area, 1e-9 * area) << what << ", polygon " << id;
  EXPECT_EQ(edgesByType(p.update->GetEdgesOutput()), edgesByType(edges)) << what;
  double range[2], wantRange[2];
  got->GetPointData()->GetArray("Irradiance")->GetRange(range);
  mesh->GetPointData()->GetArray("Irradiance")->GetRange(wantRange);
  EXPECT_NEAR(range[1], wantRange[1], 1e-9 * wantRange[1]) << what;
  EXPECT_NEAR(range[0], wantRange[0], 1e-9 * wantRange[1]) << what;
  // The exact irradiance of the refined mesh, too.
  p.irradiance->Update();
  vtkPolyData* lit = p.irradiance->GetOutput();
  ASSERT_GT(lit->GetNumberOfCells(), 0) << what;
  EXPECT_NEAR(p.irradiance->GetMaximumIrradiance(), wantRange[1], 1e-6 * wantRange[1]) << what;
}

TEST(TestPenumbraObjectOffsets, AnOffsetIsAnIncrementalUpdateEqualToAFullBuild) {
  test::Pipeline p(test::slabStepsScene());
  test::ExecutionCounter sourceRuns(p.source), indexRuns(p.index), updateRuns(p.update);
  p.source->SetFrame(1);
  p.update->Update();
  vtkPenumbraShadowState* state = p.index->GetShadowState();
  ASSERT_EQ(state->GetNumberOfFullBuilds(), 1);
  vtkPenumbraSceneHandle* first = vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput());
  ASSERT_NE(first, nullptr);
  const auto scene = first->GetScene();
  const FrameGeometry pose = *first->GetFrameGeometry();
  EXPECT_EQ(first->GetFrame(), 1);
  EXPECT_EQ(first->GetPoseFrame(), 1);

  // A nudge of 4 cm in x, 2 cm in -y, 1 cm up: the slab's polygons move by
  // exactly that, the floor's stay.
  ASSERT_TRUE(p.source->SetObjectOffset(kSlab, 0.04, -0.02, 0.01, 0.0, 1.0));
  EXPECT_EQ(p.source->GetNumberOfObjectOffsets(), 1);
  p.update->Update();
  EXPECT_EQ(sourceRuns.executions, 2);
  EXPECT_EQ(indexRuns.executions, 2);
  EXPECT_EQ(updateRuns.executions, 2);
  vtkPenumbraSceneHandle* moved = vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput());
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->GetScene(), scene) << "a nudge must not reload the scene";
  EXPECT_EQ(p.source->GetNumberOfLoads(), 1);
  EXPECT_EQ(moved->GetPoseFrame(), 1);
  EXPECT_GE(moved->GetFrame(), moved->GetNumberOfFrames()) << "an offset geometry is labelled past the file's frames";
  const FrameGeometry& nudged = *moved->GetFrameGeometry();
  ASSERT_EQ(nudged.polygons.size(), pose.polygons.size());
  for (std::size_t i = 0; i < pose.polygons.size(); ++i) {
    const bool slab = pose.polygons[i].objectIndex == kSlab;
    ASSERT_EQ(nudged.polygons[i].vertices.size(), pose.polygons[i].vertices.size());
    for (std::size_t v = 0; v < pose.polygons[i].vertices.size(); ++v) {
      const Vec3 want = pose.polygons[i].vertices[v] + (slab ? Vec3(0.04, -0.02, 0.01) : Vec3(0, 0, 0));
      for (int axis = 0; axis < 3; ++axis) {
        if (slab) EXPECT_NEAR(nudged.polygons[i].vertices[v][axis], want[axis], 1e-12) << "polygon " << i;
        else EXPECT_EQ(nudged.polygons[i].vertices[v][axis], want[axis]) << "polygon " << i;
      }
    }
  }
  EXPECT_TRUE(state->GetLastUpdateIncremental()) << state->GetLastUpdateReason();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 1);
  EXPECT_EQ(state->GetLastReport().movedObjects, std::vector<int>{kSlab});
  EXPECT_EQ(state->GetFrame(), moved->GetFrame());
  expectEqualsFromScratch(p, "after a translation");

  // The same offsets again change nothing: no re-execution...
  ASSERT_TRUE(p.source->SetObjectOffset(kSlab, 0.04, -0.02, 0.01, 0.0, 1.0));
  p.update->Update();
  EXPECT_EQ(sourceRuns.executions, 2);
  // ... and a forced re-execution finds the solution already there.
  const int label = moved->GetFrame();
  p.source->Modified();
  p.update->Update();
  EXPECT_EQ(sourceRuns.executions, 3);
  EXPECT_EQ(vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput())->GetFrame(), label);
  EXPECT_EQ(state->GetLastAdvance(), vtkPenumbraShadowState::NOTHING);
  EXPECT_EQ(state->GetNumberOfUpdates(), 1);

  // Turned by 5 degrees about z and scaled by 0.9 on top: incremental again.
  ASSERT_TRUE(p.source->SetObjectOffset(kSlab, 0.04, -0.02, 0.01, 5.0, 0.9));
  p.update->Update();
  EXPECT_NE(vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput())->GetFrame(), label);
  EXPECT_TRUE(state->GetLastUpdateIncremental()) << state->GetLastUpdateReason();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 2);
  expectEqualsFromScratch(p, "after a turn and a scale");
  {
    // The turn and the scale are about the slab's box centre: it stays put.
    Box3 before, after;
    for (const ScenePolygon& polygon : pose.polygons)
      if (polygon.objectIndex == kSlab) before.add(polygon.bounds);
    for (const ScenePolygon& polygon :
         vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput())->GetFrameGeometry()->polygons)
      if (polygon.objectIndex == kSlab) after.add(polygon.bounds);
    const Vec3 shift = after.center() - before.center() - Vec3(0.04, -0.02, 0.01);
    EXPECT_NEAR(shift.x, 0.0, 1e-12);
    EXPECT_NEAR(shift.y, 0.0, 1e-12);
    EXPECT_NEAR(shift.z, 0.0, 1e-12);
  }

  // Another frame keeps the offset on top of that frame's pose.
  p.source->SetFrame(2);
  p.update->Update();
  EXPECT_EQ(vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput())->GetPoseFrame(), 2);
  EXPECT_TRUE(state->GetLastUpdateIncremental()) << state->GetLastUpdateReason();
  expectEqualsFromScratch(p, "frame 2 with the offset");

  // Cleared: the file's frame 2 exactly, still incremental.
  p.source->ClearObjectOffsets();
  EXPECT_EQ(p.source->GetNumberOfObjectOffsets(), 0);
  p.update->Update();
  vtkPenumbraSceneHandle* back = vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput());
  EXPECT_EQ(back->GetFrame(), 2);
  const FrameGeometry file2 = scene->frame(2);
  for (std::size_t i = 0; i < file2.polygons.size(); ++i)
    EXPECT_EQ(back->GetFrameGeometry()->polygons[i].vertices, file2.polygons[i].vertices) << "polygon " << i;
  EXPECT_EQ(state->GetFrame(), 2);
  EXPECT_TRUE(state->GetLastUpdateIncremental()) << state->GetLastUpdateReason();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 4);
  expectEqualsFromScratch(p, "offsets cleared");
}

TEST(TestPenumbraObjectOffsets, StaticUnknownAndBadOffsetsAreRefused) {
  vtkNew<vtkPenumbraSceneSource> source;
  test::ErrorCatcher errors;
  errors.watch(source);
  source->SetFileName(test::tinyBoxScene().c_str());
  const vtkMTimeType before = source->GetMTime();
  EXPECT_FALSE(source->SetObjectOffset(0, 0.1, 0, 0, 0, 1));  // the floor: static
  EXPECT_FALSE(source->SetObjectOffset(2, 0.1, 0, 0, 0, 1));  // no such object
  EXPECT_FALSE(source->SetObjectOffset(-1, 0.1, 0, 0, 0, 1));
  EXPECT_FALSE(source->SetObjectOffset(1, 0.1, 0, 0, 0, 0.0));  // scale 0
  EXPECT_FALSE(source->SetObjectOffset(1, std::nan(""), 0, 0, 0, 1));
  ASSERT_EQ(errors.errors.size(), 5u);
  EXPECT_NE(errors.errors[0].find("is static"), std::string::npos) << errors.errors[0];
  EXPECT_NE(errors.errors[1].find("no object 2"), std::string::npos) << errors.errors[1];
  EXPECT_NE(errors.errors[3].find("not positive"), std::string::npos) << errors.errors[3];
  EXPECT_EQ(source->GetNumberOfObjectOffsets(), 0);
  EXPECT_EQ(source->GetNumberOfObjects(), 2);
  EXPECT_EQ(source->GetMTime(), before) << "a refused offset must not modify the source";

  // An identity offset is none; the box's offset reads back.
  EXPECT_TRUE(source->SetObjectOffset(1, 0, 0, 0, 360.0, 1));
  EXPECT_EQ(source->GetNumberOfObjectOffsets(), 0);
  EXPECT_EQ(source->GetMTime(), before);
  EXPECT_TRUE(source->SetObjectOffset(1, 0.02, 0, -0.02, 5, 1.1));
  EXPECT_GT(source->GetMTime(), before);
  double offset[5];
  ASSERT_TRUE(source->GetObjectOffset(1, offset));
  EXPECT_EQ(offset[0], 0.02);
  EXPECT_EQ(offset[2], -0.02);
  EXPECT_EQ(offset[3], 5.0);
  EXPECT_EQ(offset[4], 1.1);
  EXPECT_FALSE(source->GetObjectOffset(0, offset));
  EXPECT_EQ(offset[4], 1.0);

  // Another file drops the offsets (they name that file's objects).
  source->SetFileName(test::slabStepsScene().c_str());
  source->Update();
  EXPECT_EQ(source->GetNumberOfObjectOffsets(), 0);
  EXPECT_EQ(vtkPenumbraSceneHandle::GetFromData(source->GetPolygonsOutput())->GetFrame(), 0);
  EXPECT_EQ(errors.errors.size(), 5u);
}

}  // namespace
}  // namespace penumbra
