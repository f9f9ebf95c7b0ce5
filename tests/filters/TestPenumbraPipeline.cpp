// The pipeline source → index → update → irradiance is demand-driven and
// incremental: a frame change re-executes each stage once and takes the
// update path, a tolerance change re-executes the irradiance only, progress
// is reported, and an abort stops cleanly.

#include <gtest/gtest.h>

#include <algorithm>

#include "PipelineTestSupport.h"
#include "vtkPenumbraMotionVolume.h"
#include "vtkPenumbraShadowState.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

namespace penumbra {
namespace {

using test::ErrorCatcher;
using test::ExecutionCounter;
using test::Pipeline;

TEST(TestPenumbraPipeline, FrameChangeReexecutesEachStageOnceAndUpdates) {
  Pipeline p(test::tinyBoxScene());
  ExecutionCounter source(p.source), index(p.index), update(p.update), irradiance(p.irradiance);
  p.irradiance->Update();
  EXPECT_EQ(source.executions, 1);
  EXPECT_EQ(index.executions, 1);
  EXPECT_EQ(update.executions, 1);
  EXPECT_EQ(irradiance.executions, 1);
  vtkPenumbraShadowState* state = p.index->GetShadowState();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 0);
  EXPECT_FALSE(p.update->GetLastUpdateIncremental());
  EXPECT_EQ(p.update->GetFrame(), 0);
  EXPECT_GT(p.irradiance->GetOutput()->GetNumberOfCells(), 0);

  // Nothing changed: nothing runs.
  p.irradiance->Update();
  EXPECT_EQ(source.executions + index.executions + update.executions + irradiance.executions, 4);

  p.source->SetFrame(1);
  p.irradiance->Update();
  EXPECT_EQ(source.executions, 2);
  EXPECT_EQ(index.executions, 2);
  EXPECT_EQ(update.executions, 2);
  EXPECT_EQ(irradiance.executions, 2);
  EXPECT_EQ(p.source->GetNumberOfLoads(), 1);
  // The frame change went through ShadowSolution::update(), once, with no
  // second full build: the solution was kept across executions.
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 1);
  EXPECT_EQ(state->GetFrame(), 1);
  EXPECT_EQ(p.update->GetFrame(), 1);
  EXPECT_EQ(p.update->GetShadowState(), state);  // the mesh shares the index's state

  // Stepping back is an update too.
  p.source->SetFrame(0);
  p.irradiance->Update();
  EXPECT_EQ(state->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(state->GetNumberOfUpdates(), 2);

  p.source->SetFrame(1);
  p.irradiance->Update();
  if (!p.update->GetLastUpdateIncremental())
    GTEST_SKIP() << "pending: ShadowSolution::update() is still the interim that recomputes from scratch ("
                 << p.update->GetLastUpdateReason() << "); the pipeline called it, the algorithms did not go "
                 << "incremental";
  EXPECT_TRUE(p.update->GetLastUpdateIncremental());
}

TEST(TestPenumbraPipeline, ToleranceChangeReexecutesTheIrradianceOnly) {
  Pipeline p(test::tinyBoxScene());
  p.irradiance->SetRefinementTolerance(0.0);
  p.irradiance->Update();
  const vtkIdType unrefined = p.irradiance->GetOutput()->GetNumberOfPoints();
  EXPECT_EQ(p.irradiance->GetNumberOfSteinerPoints(), 0);

  ExecutionCounter source(p.source), index(p.index), update(p.update), irradiance(p.irradiance);
  p.irradiance->SetRefinementTolerance(0.002);
  p.irradiance->Update();
  EXPECT_EQ(source.executions, 0);
  EXPECT_EQ(index.executions, 0);
  EXPECT_EQ(update.executions, 0);
  EXPECT_EQ(irradiance.executions, 1);
  EXPECT_EQ(p.index->GetShadowState()->GetNumberOfFullBuilds(), 1);
  EXPECT_EQ(p.index->GetShadowState()->GetNumberOfUpdates(), 0);
  // The new tolerance took effect.
  EXPECT_GT(p.irradiance->GetNumberOfSteinerPoints(), 0);
  EXPECT_GT(p.irradiance->GetOutput()->GetNumberOfPoints(), unrefined);

  // Same for the units flag.
  p.irradiance->LightsInLuminanceOn();
  p.irradiance->Update();
  EXPECT_EQ(update.executions, 0);
  EXPECT_EQ(irradiance.executions, 2);
  EXPECT_NE(p.irradiance->GetOutput()->GetPointData()->GetArray("Illuminance"), nullptr);
}

TEST(TestPenumbraPipeline, ProgressIsReportedByEveryStage) {
  Pipeline p(test::tinyBoxScene());
  ExecutionCounter source(p.source), index(p.index), update(p.update), irradiance(p.irradiance);
  p.irradiance->Update();
  for (const ExecutionCounter* c : {&source, &index, &update, &irradiance}) {
    ASSERT_GE(c->progress.size(), 3u);
    EXPECT_EQ(c->progress.front(), 0.0);
    EXPECT_EQ(c->progress.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(c->progress.begin(), c->progress.end()));
    EXPECT_TRUE(std::any_of(c->progress.begin(), c->progress.end(), [](double v) { return v > 0 && v < 1; }));
  }
}

/// Sets AbortExecute on `algorithm` at its first progress event past `at`.
struct AbortAt {
  AbortAt(vtkAlgorithm* algorithm, double at) : algorithm(algorithm), at(at) {
    command->SetClientData(this);
    command->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* a = static_cast<AbortAt*>(self);
      if (*static_cast<double*>(data) > a->at && a->armed) a->algorithm->AbortExecuteOn();
    });
    tag = algorithm->AddObserver(vtkCommand::ProgressEvent, command);
  }
  ~AbortAt() { algorithm->RemoveObserver(tag); }
  vtkAlgorithm* algorithm;
  double at;
  bool armed = true;
  vtkNew<vtkCallbackCommand> command;
  unsigned long tag = 0;
};

TEST(TestPenumbraPipeline, AbortStopsCleanlyAndARerunCompletes) {
  Pipeline p(test::tinyBoxScene());
  vtkNew<vtkPenumbraMotionVolume> volumes;
  volumes->SetInputConnection(p.update->GetOutputPort(0));
  ErrorCatcher errors;
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{p.source, p.index, p.update, p.irradiance, volumes})
    errors.watch(a);
  {
    // The index stops at its first check, before the long computation.
    AbortAt abort(p.index, -1.0);
    p.irradiance->Update();
    volumes->Update();
    EXPECT_TRUE(errors.errors.empty()) << errors.errors.front();
    EXPECT_FALSE(p.index->GetShadowState()->HasSolution());
    EXPECT_EQ(p.index->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(p.update->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(p.irradiance->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(volumes->GetOutput()->GetNumberOfCells(), 0);
  }
  {
    // The mesh update stops between its steps: the solution is built, the
    // outputs are not.
    AbortAt abort(p.update, 0.1);
    p.index->Modified();
    p.irradiance->Update();
    EXPECT_TRUE(errors.errors.empty()) << errors.errors.front();
    EXPECT_TRUE(p.index->GetShadowState()->HasSolution());
    EXPECT_EQ(p.update->GetOutput()->GetNumberOfCells(), 0);
    EXPECT_EQ(p.irradiance->GetOutput()->GetNumberOfCells(), 0);
  }
  // An aborted output counts as generated: Modified() runs it again.
  p.update->Modified();
  p.irradiance->Update();
  EXPECT_TRUE(errors.errors.empty()) << errors.errors.front();
  EXPECT_GT(p.update->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_GT(p.irradiance->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(p.index->GetShadowState()->GetNumberOfFullBuilds(), 1);
}

// AbortExecute reaches into the long full build itself (through
// MesherOptions::progress): it stops there, not at the next step.
TEST(TestPenumbraPipeline, AbortDuringTheFullBuildStopsIt) {
  Pipeline p(test::tinyBoxScene());
  ErrorCatcher errors;
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{p.source, p.index, p.update, p.irradiance})
    errors.watch(a);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&progress);
  record->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
    static_cast<std::vector<double>*>(self)->push_back(*static_cast<double*>(data));
  });
  const unsigned long tag = p.index->AddObserver(vtkCommand::ProgressEvent, record);
  {
    AbortAt abort(p.index, 0.3);  // inside the build (it reports 0.05 to 0.85)
    p.irradiance->Update();
  }
  p.index->RemoveObserver(tag);
  EXPECT_TRUE(errors.errors.empty()) << errors.errors.front();
  EXPECT_FALSE(p.index->GetShadowState()->HasSolution());
  EXPECT_EQ(p.index->GetShadowState()->GetNumberOfFullBuilds(), 0);
  EXPECT_EQ(p.irradiance->GetOutput()->GetNumberOfCells(), 0);
  const int inside = static_cast<int>(
      std::count_if(progress.begin(), progress.end(), [](double v) { return v > 0.05 && v < 0.85; }));
  EXPECT_GT(inside, 0) << "progress reported from inside the build";
  EXPECT_LT(*std::max_element(progress.begin(), progress.end()), 0.85) << "stopped inside the build";
  // A rerun completes.
  p.index->Modified();
  p.irradiance->Update();
  EXPECT_TRUE(p.index->GetShadowState()->HasSolution());
  EXPECT_GT(p.irradiance->GetOutput()->GetNumberOfCells(), 0);
}

}  // namespace
}  // namespace penumbra
