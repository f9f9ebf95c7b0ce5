#include "BatchPipeline.h"

#include <initializer_list>

#include "PenumbraVTKErrorCapture.h"
#include "scene/SceneError.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPenumbraBackprojectionIrradiance.h"
#include "vtkPenumbraMeshUpdate.h"
#include "vtkPenumbraSceneSource.h"
#include "vtkPenumbraShadowState.h"
#include "vtkPenumbraSurfaceIndex.h"
#include "vtkPolyData.h"

namespace penumbra::batch {

struct BatchPipeline::Impl {
  std::string scenePath;
  vtkNew<vtkPenumbraSceneSource> source;
  vtkNew<vtkPenumbraSurfaceIndex> index;
  vtkNew<vtkPenumbraMeshUpdate> meshUpdate;
  vtkNew<vtkPenumbraBackprojectionIrradiance> irradiance;
  detail::VTKErrorCapture capture;
  std::function<void(const std::string&, double)> report;
  vtkNew<vtkCallbackCommand> progress;

  void check(int k) {
    if (capture.hasError()) throw InputError(capture.reason());
    vtkPenumbraShadowState* state = index->GetShadowState();
    if (!state->HasSolution() || state->GetFrame() != k)
      throw InputError(scenePath + ": frame " + std::to_string(k) + ": the pipeline produced no solution");
  }
};

BatchPipeline::BatchPipeline(const std::string& scenePath, int gridResolution, double tolerance,
                             const std::string& lights, const std::string& receivers, bool boundariesOnly,
                             bool sceneAnalysis, bool seedBackprojections, bool incrementalUpdates)
    : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  p.scenePath = scenePath;
  p.source->SetFileName(scenePath.c_str());
  p.index->SetInputConnection(p.source->GetOutputPort(0));
  p.index->SetGridResolution(gridResolution, gridResolution, gridResolution);
  p.index->SetLightSubset(lights.c_str());
  p.index->SetReceiverSubset(receivers.c_str());
  p.index->SetBoundariesOnly(boundariesOnly);
  p.index->SetSceneAnalysis(sceneAnalysis);
  p.index->SetSeedBackprojections(seedBackprojections);
  p.index->SetIncrementalUpdates(incrementalUpdates);
  p.meshUpdate->SetInputConnection(p.index->GetOutputPort(0));
  p.meshUpdate->GenerateMeshOff();  // the irradiance filter lights the mesh
  p.irradiance->SetInputConnection(p.meshUpdate->GetOutputPort(0));
  p.irradiance->SetRefinementTolerance(tolerance);
  for (vtkAlgorithm* filter :
       std::initializer_list<vtkAlgorithm*>{p.source, p.index, p.meshUpdate, p.irradiance}) {
    p.capture.watch(filter);
    p.capture.watch(filter->GetExecutive());
  }
}

BatchPipeline::~BatchPipeline() = default;

void BatchPipeline::solve(int k, bool fromScratch) {
  impl_->source->SetFrame(k);
  if (fromScratch) impl_->index->GetShadowState()->Reset();
  impl_->index->Update();
  impl_->check(k);
}

void BatchPipeline::light(int k, bool fromScratch) {
  impl_->source->SetFrame(k);
  if (fromScratch) impl_->index->GetShadowState()->Reset();
  impl_->irradiance->Update();
  impl_->check(k);
}

void BatchPipeline::reportProgress(std::function<void(const std::string& stage, double fraction)> report) {
  Impl& p = *impl_;
  p.report = std::move(report);
  p.progress->SetClientData(&p);
  p.progress->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void* callData) {
    const Impl& self = *static_cast<Impl*>(clientData);
    if (!self.report || !callData) return;
    const char* stage = caller == self.index.GetPointer()        ? "discontinuity mesh"
                        : caller == self.meshUpdate.GetPointer() ? "mesh update"
                                                                 : "backprojections and irradiance";
    self.report(stage, *static_cast<double*>(callData));
  });
  for (vtkAlgorithm* filter : std::initializer_list<vtkAlgorithm*>{p.index, p.meshUpdate, p.irradiance})
    filter->AddObserver(vtkCommand::ProgressEvent, p.progress);
}

vtkPenumbraShadowState* BatchPipeline::state() const { return impl_->index->GetShadowState(); }
vtkPolyData* BatchPipeline::litMesh() const { return impl_->irradiance->GetOutput(); }
vtkPolyData* BatchPipeline::edges() const { return impl_->meshUpdate->GetEdgesOutput(); }

}  // namespace penumbra::batch
