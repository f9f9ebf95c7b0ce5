// vtkPenumbraMeshUpdate: the mesh, edges and modified regions of the frame,
// equal to a solution built from scratch for that frame after any sequence
// of frame changes; its own state when fed by the source directly; a full
// build when the scene changes.

#include "vtkPenumbraMeshUpdate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "PenumbraMeshIO.h"
#include "PenumbraSceneIO.h"
#include "PipelineTestSupport.h"
#include "meshing/ShadowSolution.h"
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

/// Total triangle area per PolygonId.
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

/// The mesh and edges of `update` equal those of a solution built from
/// scratch for frame k (up to face ids: compared per polygon and type).
void expectEqualsFromScratch(vtkPenumbraMeshUpdate* update, const Scene& scene, int k) {
  const ShadowSolution scratch(scene, scene.frame(k));
  vtkSmartPointer<vtkPolyData> mesh = litMeshPolyData(scratch.litTriangles());
  vtkSmartPointer<vtkPolyData> edges = meshEdgesPolyData(meshEdgeRecords(scratch.mesher().meshes()));
  vtkPolyData* got = update->GetMeshOutput();
  EXPECT_EQ(got->GetNumberOfCells(), mesh->GetNumberOfCells()) << "frame " << k;
  EXPECT_EQ(got->GetNumberOfPoints(), mesh->GetNumberOfPoints()) << "frame " << k;
  const auto gotArea = areaByPolygon(got), wantArea = areaByPolygon(mesh);
  ASSERT_EQ(gotArea.size(), wantArea.size());
  for (const auto& [id, area] : wantArea) EXPECT_NEAR(gotArea.at(id), area, 1e-9 * area) << "polygon " << id;
  EXPECT_EQ(edgesByType(update->GetEdgesOutput()), edgesByType(edges)) << "frame " << k;
  double range[2], wantRange[2];
  got->GetPointData()->GetArray("Irradiance")->GetRange(range);
  mesh->GetPointData()->GetArray("Irradiance")->GetRange(wantRange);
  EXPECT_NEAR(range[1], wantRange[1], 1e-9 * wantRange[1]);
  EXPECT_NEAR(range[0], wantRange[0], 1e-9 * wantRange[1]);
}

TEST(TestPenumbraMeshUpdate, EachFrameEqualsAFullBuildOfIt) {
  const Scene scene = loadSceneWithVTKMeshes(test::slabStepsScene()).scene;
  test::Pipeline p(test::slabStepsScene());
  for (int k : {0, 1, 2, 0}) {
    p.source->SetFrame(k);
    p.update->Update();
    EXPECT_EQ(p.update->GetFrame(), k);
    expectEqualsFromScratch(p.update, scene, k);
    for (int port = 0; port < 3; ++port) {
      vtkDataObject* out = p.update->GetOutputDataObject(port);
      EXPECT_EQ(vtkPenumbraShadowState::GetFromData(out), p.index->GetShadowState()) << "port " << port;
    }
    // R2d: as many polygons as pieces in the report, on real receivers.
    vtkPolyData* regions = p.update->GetModifiedRegionsOutput();
    const UpdateReport& report = p.index->GetShadowState()->GetLastReport();
    vtkIdType pieces = 0;
    for (const ModifiedRegion& r : report.modifiedRegions)
      for (const auto& piece : r.pieces) pieces += piece.size() >= 3 ? 1 : 0;
    EXPECT_EQ(regions->GetNumberOfCells(), pieces);
    ASSERT_NE(regions->GetCellData()->GetArray("PolygonId"), nullptr);
    ASSERT_NE(regions->GetCellData()->GetArray("LightId"), nullptr);
    if (report.incremental) EXPECT_GT(pieces, 0) << "an incremental update with no modified region";
  }
  EXPECT_EQ(p.index->GetShadowState()->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(p.index->GetShadowState()->GetNumberOfUpdates(), 3);
  EXPECT_GE(p.update->GetLastUpdateSeconds(), 0.0);
}

TEST(TestPenumbraMeshUpdate, FedByTheSourceItHoldsItsOwnSolution) {
  vtkNew<vtkPenumbraSceneSource> source;
  vtkNew<vtkPenumbraMeshUpdate> update;
  source->SetFileName(test::tinyBoxScene().c_str());
  update->SetInputConnection(source->GetOutputPort());
  update->Update();
  vtkPenumbraShadowState* state = update->GetShadowState();
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_GT(update->GetMeshOutput()->GetNumberOfCells(), 0);
  source->SetFrame(1);
  update->Update();
  EXPECT_EQ(update->GetShadowState(), state);
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 1);
  EXPECT_EQ(update->GetFrame(), 1);
}

TEST(TestPenumbraMeshUpdate, AnotherSceneIsBuiltFromScratch) {
  test::Pipeline p(test::tinyBoxScene());
  p.update->Update();
  p.source->SetFileName(test::slabStepsScene().c_str());
  p.update->Update();
  vtkPenumbraShadowState* state = p.index->GetShadowState();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 2);
  EXPECT_EQ(state->GetNumberOfUpdates(), 0);
  EXPECT_FALSE(p.update->GetLastUpdateIncremental());
  EXPECT_STREQ(p.update->GetLastUpdateReason(), "full build: another scene");
  EXPECT_EQ(p.update->GetLastUpdateFacesModified(), 0);
  const Scene scene = loadSceneWithVTKMeshes(test::slabStepsScene()).scene;
  expectEqualsFromScratch(p.update, scene, 0);
}

}  // namespace
}  // namespace penumbra
