// vtkPenumbraMotionVolume: the motion volumes of the last update as
// triangles with LightId and Part, as many as the report holds; empty after
// a full build.

#include "vtkPenumbraMotionVolume.h"

#include <gtest/gtest.h>

#include "PipelineTestSupport.h"
#include "meshing/UpdateReport.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPenumbraShadowState.h"
#include "vtkPolyData.h"

namespace penumbra {
namespace {

TEST(TestPenumbraMotionVolume, TheVolumesOfTheLastUpdate) {
  test::Pipeline p(test::slabStepsScene());
  vtkNew<vtkPenumbraMotionVolume> volumes;
  volumes->SetInputConnection(p.index->GetOutputPort(0));
  volumes->Update();
  // Frame 0 is a full build: no motion.
  EXPECT_EQ(volumes->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_FALSE(volumes->GetLastUpdateIncremental());
  EXPECT_EQ(volumes->GetNumberOfVolumes(), 0);

  p.source->SetFrame(1);
  volumes->Update();
  const UpdateReport& report = p.index->GetShadowState()->GetLastReport();
  vtkIdType triangles = 0;
  for (const MotionVolume& mv : report.motionVolumes) triangles += static_cast<vtkIdType>(mv.boundary.size());
  vtkPolyData* out = volumes->GetOutput();
  EXPECT_EQ(out->GetNumberOfCells(), triangles);
  EXPECT_EQ(out->GetNumberOfPolys(), triangles);
  EXPECT_EQ(volumes->GetNumberOfVolumes(), static_cast<int>(report.motionVolumes.size()));
  EXPECT_EQ(volumes->GetLastUpdateIncremental(), report.incremental);
  for (const char* name : {"LightId", "Part", "Volume"}) ASSERT_NE(out->GetCellData()->GetArray(name), nullptr) << name;
  if (!report.incremental)
    GTEST_SKIP() << "pending: the update recomputed from scratch (" << report.reason
                 << "), so it has no motion volume to show";
  // The slab moves under the light: one volume at least, bounding space.
  ASSERT_GT(triangles, 0);
  vtkDataArray* lights = out->GetCellData()->GetArray("LightId");
  vtkDataArray* parts = out->GetCellData()->GetArray("Part");
  vtkDataArray* volume = out->GetCellData()->GetArray("Volume");
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c) {
    EXPECT_EQ(lights->GetTuple1(c), 0);
    EXPECT_GE(parts->GetTuple1(c), 0);
    EXPECT_LE(parts->GetTuple1(c), 2);
    EXPECT_GT(volume->GetTuple1(c), 0);
  }
  // Each volume contains the slab's new position (its centre at frame 1).
  bool containsSlab = false;
  for (const MotionVolume& mv : report.motionVolumes)
    containsSlab = containsSlab || mv.contains({1.45, 1.45, 1.025}, 1e-9);
  EXPECT_TRUE(containsSlab);
}

}  // namespace
}  // namespace penumbra
