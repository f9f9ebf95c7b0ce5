#pragma once
// Helpers for the pipeline filters' tests: counting executions and progress
// through the events VTK's executive fires (StartEvent before RequestData),
// capturing VTK errors instead of printing them, and the test scenes.

#include <string>
#include <vector>

#include "vtkAlgorithm.h"
#include "vtkPenumbraBackprojectionIrradiance.h"
#include "vtkPenumbraMeshUpdate.h"
#include "vtkPenumbraSceneSource.h"
#include "vtkPenumbraSurfaceIndex.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

namespace penumbra::test {

/// tests/data/scenes/tiny-box.scene.json: floor + floating box, 2 frames.
inline std::string tinyBoxScene() { return std::string(PENUMBRA_TEST_DATA_DIR) + "/scenes/tiny-box.scene.json"; }
/// tests/filters/data/slab-steps.scene.json: floor, sliding slab, 3 frames.
inline std::string slabStepsScene() { return std::string(PENUMBRA_FILTER_TEST_DATA_DIR) + "/slab-steps.scene.json"; }

/// Counts the executions (StartEvent) of one algorithm and records its
/// progress values (ProgressEvent).
class ExecutionCounter {
 public:
  explicit ExecutionCounter(vtkAlgorithm* algorithm) : algorithm_(algorithm) {
    start_->SetClientData(this);
    start_->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<ExecutionCounter*>(self)->executions;
    });
    progress_->SetClientData(this);
    progress_->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      static_cast<ExecutionCounter*>(self)->progress.push_back(*static_cast<double*>(data));
    });
    startTag_ = algorithm->AddObserver(vtkCommand::StartEvent, start_);
    progressTag_ = algorithm->AddObserver(vtkCommand::ProgressEvent, progress_);
  }
  ~ExecutionCounter() {
    algorithm_->RemoveObserver(startTag_);
    algorithm_->RemoveObserver(progressTag_);
  }
  ExecutionCounter(const ExecutionCounter&) = delete;
  ExecutionCounter& operator=(const ExecutionCounter&) = delete;

  int executions = 0;
  std::vector<double> progress;

 private:
  vtkAlgorithm* algorithm_;
  vtkNew<vtkCallbackCommand> start_, progress_;
  unsigned long startTag_ = 0, progressTag_ = 0;
};

/// Collects the error messages of algorithms (and their executives) instead
/// of printing them.
class ErrorCatcher {
 public:
  void watch(vtkAlgorithm* algorithm) {
    for (vtkObject* o : {static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive())}) {
      vtkNew<vtkCallbackCommand> command;
      command->SetClientData(this);
      command->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
        static_cast<ErrorCatcher*>(self)->errors.emplace_back(data ? static_cast<const char*>(data) : "");
      });
      o->AddObserver(vtkCommand::ErrorEvent, command);
      commands_.push_back(command.Get());
    }
  }
  std::vector<std::string> errors;

 private:
  std::vector<vtkSmartPointer<vtkCallbackCommand>> commands_;
};

/// source → index → update → irradiance, the pipeline of the issue.
struct Pipeline {
  vtkNew<vtkPenumbraSceneSource> source;
  vtkNew<vtkPenumbraSurfaceIndex> index;
  vtkNew<vtkPenumbraMeshUpdate> update;
  vtkNew<vtkPenumbraBackprojectionIrradiance> irradiance;

  explicit Pipeline(const std::string& scene) {
    source->SetFileName(scene.c_str());
    index->SetInputConnection(source->GetOutputPort(0));
    update->SetInputConnection(index->GetOutputPort(0));
    irradiance->SetInputConnection(update->GetOutputPort(0));
  }
};

}  // namespace penumbra::test
