// The options asking for less (issue 9) on vtkPenumbraSurfaceIndex: the
// defaults are the complete exact result; each setting reaches the mesher
// through the shadow state and a change rebuilds, saying why; a subset that
// is not a list of indices is a VTK error, not a crash.

#include <gtest/gtest.h>

#include "PipelineTestSupport.h"
#include "meshing/ShadowSolution.h"
#include "vtkNew.h"
#include "vtkPenumbraSceneSource.h"
#include "vtkPenumbraShadowState.h"
#include "vtkPenumbraSurfaceIndex.h"

namespace penumbra {
namespace {

TEST(TestPenumbraSceneAnalysisOptions, DefaultsAreTheCompleteResult) {
  vtkNew<vtkPenumbraSurfaceIndex> index;
  EXPECT_TRUE(index->GetSceneAnalysis());
  EXPECT_FALSE(index->GetBoundariesOnly());
  EXPECT_FALSE(index->GetKeepIncrementalStructures());
  EXPECT_EQ(index->GetLightSubset(), nullptr);
  EXPECT_EQ(index->GetReceiverSubset(), nullptr);
}

TEST(TestPenumbraSceneAnalysisOptions, SettingsReachTheMesherAndRebuild) {
  vtkNew<vtkPenumbraSceneSource> source;
  vtkNew<vtkPenumbraSurfaceIndex> index;
  source->SetFileName(test::tinyBoxScene().c_str());
  index->SetInputConnection(source->GetOutputPort());
  index->Update();
  vtkPenumbraShadowState* state = index->GetShadowState();
  ASSERT_TRUE(state->HasSolution());
  EXPECT_EQ(state->GetSolution()->mesher().analysis().receiversAsked(), 7);

  index->SetReceiverSubset("0");
  index->SetBoundariesOnly(true);
  index->Update();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 2);
  EXPECT_STREQ(state->GetLastUpdateReason(), "full build: meshing options changed");
  const DiscontinuityMesher& mesher = state->GetSolution()->mesher();
  EXPECT_EQ(mesher.analysis().receiversAsked(), 1);
  EXPECT_TRUE(mesher.analysis().receiverAsked(0));
  for (const ReceiverMesh& mesh : mesher.meshes())
    for (const MeshEdge& edge : mesh.edges())
      for (const EdgeSource& s : edge.sources)
        EXPECT_TRUE(s.type == EventType::PolygonBoundary || s.type == EventType::EvLightVertex ||
                    s.type == EventType::EvLightEdge || s.type == EventType::Contact);

  index->Update();  // nothing changed: nothing rebuilt
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 2);
}

TEST(TestPenumbraSceneAnalysisOptions, ASubsetThatIsNoListIsAnError) {
  vtkNew<vtkPenumbraSceneSource> source;
  vtkNew<vtkPenumbraSurfaceIndex> index;
  source->SetFileName(test::tinyBoxScene().c_str());
  index->SetInputConnection(source->GetOutputPort());
  index->SetLightSubset("first");
  test::ErrorCatcher errors;
  errors.watch(index);
  index->Update();
  EXPECT_FALSE(index->GetShadowState()->HasSolution());
  std::string text;
  for (const std::string& e : errors.errors) text += e;
  EXPECT_NE(text.find("LightSubset"), std::string::npos) << text;
}

}  // namespace
}  // namespace penumbra
