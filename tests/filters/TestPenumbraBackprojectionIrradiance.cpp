// vtkPenumbraBackprojectionIrradiance: exact irradiance at every vertex of
// the refined mesh (against the reference path of a solution built from
// scratch), the refinement tolerance honoured at triangle centroids, the
// optional Illuminance array, the contract's arrays.

#include "vtkPenumbraBackprojectionIrradiance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "PenumbraSceneIO.h"
#include "PipelineTestSupport.h"
#include "irradiance/ReferenceIrradiance.h"
#include "scene/Scene.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

namespace penumbra {
namespace {

Vec3 point(vtkPolyData* poly, vtkIdType id) {
  double p[3];
  poly->GetPoint(id, p);
  return {p[0], p[1], p[2]};
}

TEST(TestPenumbraBackprojectionIrradiance, VerticesAreExactAndTheToleranceHolds) {
  const Scene scene = loadSceneWithVTKMeshes(test::slabStepsScene()).scene;
  test::Pipeline p(test::slabStepsScene());
  const double tolerance = 0.02;
  p.irradiance->SetRefinementTolerance(tolerance);
  for (int k : {0, 2}) {
    p.source->SetFrame(k);
    p.irradiance->Update();
    vtkPolyData* lit = p.irradiance->GetOutput();
    ASSERT_GT(lit->GetNumberOfCells(), 0);
    vtkDataArray* e = lit->GetPointData()->GetArray("Irradiance");
    vtkDataArray* ids = lit->GetCellData()->GetArray("PolygonId");
    ASSERT_TRUE(e && ids);
    ASSERT_NE(lit->GetCellData()->GetArray("FaceId"), nullptr);
    EXPECT_EQ(lit->GetPointData()->GetArray("Illuminance"), nullptr);

    const FrameGeometry frame = scene.frame(k);
    const ReferenceIrradiance reference(scene, frame);
    const double maximum = p.irradiance->GetMaximumIrradiance();
    ASSERT_GT(maximum, 0.0);
    // Every 7th triangle: its corners exact, its centroid within the tolerance.
    int checked = 0;
    double worstCorner = 0, worstCentroid = 0;
    for (vtkIdType c = 0; c < lit->GetNumberOfCells(); c += 7) {
      vtkIdType n;
      const vtkIdType* pts;
      lit->GetCellPoints(c, n, pts);
      ASSERT_EQ(n, 3);
      const int polygon = static_cast<int>(ids->GetTuple1(c));
      Vec3 centroid;
      double interpolated = 0;
      for (int i = 0; i < 3; ++i) {
        const Vec3 v = point(lit, pts[i]);
        const double exact = reference.irradiance(v, polygon);
        worstCorner = std::fmax(worstCorner, std::fabs(e->GetTuple1(pts[i]) - exact));
        centroid += v / 3.0;
        interpolated += e->GetTuple1(pts[i]) / 3.0;
      }
      worstCentroid = std::fmax(worstCentroid, std::fabs(interpolated - reference.irradiance(centroid, polygon)));
      ++checked;
    }
    EXPECT_GT(checked, 20);
    EXPECT_LE(worstCorner, 1e-9 * maximum) << "frame " << k;
    // Refinement samples pass at half the tolerance; allow the full tolerance elsewhere.
    EXPECT_LE(worstCentroid, tolerance * maximum) << "frame " << k;
  }
}

TEST(TestPenumbraBackprojectionIrradiance, IlluminanceWhenTheLightsAreLuminances) {
  test::Pipeline p(test::tinyBoxScene());
  p.irradiance->LightsInLuminanceOn();
  p.irradiance->Update();
  vtkPolyData* lit = p.irradiance->GetOutput();
  vtkDataArray* e = lit->GetPointData()->GetArray("Irradiance");
  vtkDataArray* lux = lit->GetPointData()->GetArray("Illuminance");
  ASSERT_TRUE(e && lux);
  EXPECT_NE(e, lux);
  EXPECT_STREQ(lit->GetPointData()->GetScalars()->GetName(), "Illuminance");
  ASSERT_EQ(lux->GetNumberOfTuples(), e->GetNumberOfTuples());
  for (vtkIdType i = 0; i < e->GetNumberOfTuples(); ++i) ASSERT_EQ(lux->GetTuple1(i), e->GetTuple1(i));
}

TEST(TestPenumbraBackprojectionIrradiance, ZeroToleranceKeepsTheConstrainedTriangulation) {
  test::Pipeline p(test::tinyBoxScene());
  p.irradiance->SetRefinementTolerance(0.0);
  p.irradiance->Update();
  EXPECT_EQ(p.irradiance->GetNumberOfSteinerPoints(), 0);
  // The mesh update's output is that triangulation, lit.
  EXPECT_EQ(p.irradiance->GetOutput()->GetNumberOfCells(), p.update->GetMeshOutput()->GetNumberOfCells());
  EXPECT_EQ(p.irradiance->GetOutput()->GetNumberOfPoints(), p.update->GetMeshOutput()->GetNumberOfPoints());
}

}  // namespace
}  // namespace penumbra
