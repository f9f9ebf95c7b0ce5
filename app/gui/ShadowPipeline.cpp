#include "ShadowPipeline.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <chrono>
#include <exception>

#include "vtkPenumbraBackprojectionIrradiance.h"
#include "vtkPenumbraMeshUpdate.h"
#include "vtkPenumbraMotionVolume.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPenumbraSceneSource.h"
#include "vtkPenumbraShadowState.h"
#include "vtkPenumbraSurfaceIndex.h"

#include "meshing/ShadowSolution.h"
#include "scene/Scene.h"

namespace penumbra::gui {

namespace {

template <class T>
vtkSmartPointer<T> copyOf(T* data) {
  auto copy = vtkSmartPointer<T>::New();
  if (data != nullptr) copy->DeepCopy(data);
  return copy;
}

/// One stage of the pipeline as the progress bar sees it: its share of the
/// whole and its name.
struct Stage {
  vtkAlgorithm* algorithm;
  double start, share;
  const char* name;
};

/// The scene analysis of the frame and what the last full build skipped by it.
std::string sceneAnalysisText(const penumbra::DiscontinuityMesher& mesher) {
  const penumbra::SkipCounts& s = mesher.stats().skips;
  std::string text = mesher.analysis().summary();
  text += "skipped in the last full build: " + std::to_string(s.featuresOfSilentPolygons) +
          " generators on polygons that shadow nothing asked for, " + std::to_string(s.horizonSearchesSkipped) +
          " horizon searches, " + std::to_string(s.lightPlaneTracesSkipped) + " light-plane traces and " +
          std::to_string(s.contactReceiversSkipped) + " contact searches on unlit receivers\n";
  text += "exact tests: " + std::to_string(s.nonEmitterPairsWithLine) + " of " +
          std::to_string(s.nonEmitterPairsConsidered) + " non-emitter pairs and " + std::to_string(s.eeeKeysWithLine) +
          " of " + std::to_string(s.eeeKeysConsidered) + " EEE candidates share a line through the light\n";
  text += std::string("incremental structures: ") + (mesher.stats().incrementalStructures ? "kept" : "not built") + "\n";
  return text;
}

}  // namespace

struct ShadowPipeline::Impl {
  vtkNew<vtkPenumbraSceneSource> source;
  vtkNew<vtkPenumbraSurfaceIndex> index;
  vtkNew<vtkPenumbraMeshUpdate> update;
  vtkNew<vtkPenumbraBackprojectionIrradiance> irradiance;
  vtkNew<vtkPenumbraMotionVolume> volumes;
  std::atomic<bool> abortRequested{false};
  ProgressCallback progress;
  std::array<Stage, 5> stages{};
  std::array<vtkNew<vtkCallbackCommand>, 5> observers;
  vtkNew<vtkCallbackCommand> errorObserver;
  std::string errors;  ///< VTK error messages of the running compute()
  bool haveResult = false;

  Impl() {
    index->SetKeepIncrementalStructures(true);  // objects are moved interactively
    index->SetInputConnection(source->GetOutputPort(0));
    update->SetInputConnection(index->GetOutputPort(0));
    irradiance->SetInputConnection(update->GetOutputPort(0));
    volumes->SetInputConnection(update->GetOutputPort(0));
    // The index makes the solution (a full build takes nearly all the time).
    stages = {{{source, 0.00, 0.02, "reading the scene"},
               {index, 0.02, 0.78, "discontinuity surfaces and mesh"},
               {update, 0.80, 0.04, "mesh update"},
               {irradiance, 0.84, 0.15, "exact irradiance, refinement"},
               {volumes, 0.99, 0.01, "motion volumes"}}};
    for (std::size_t i = 0; i < stages.size(); ++i) {
      observers[i]->SetClientData(this);
      observers[i]->SetCallback([](vtkObject* caller, unsigned long, void* self, void* data) {
        auto* impl = static_cast<Impl*>(self);
        auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
        // The executive clears AbortExecute when a stage starts: set it again
        // at each of the stage's checks.
        if (impl->abortRequested && algorithm != nullptr) algorithm->AbortExecuteOn();
        if (!impl->progress) return;
        for (const Stage& s : impl->stages)
          if (s.algorithm == algorithm) impl->progress(s.start + s.share * *static_cast<double*>(data), s.name);
      });
      stages[i].algorithm->AddObserver(vtkCommand::ProgressEvent, observers[i]);
    }
    errorObserver->SetClientData(this);
    errorObserver->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* impl = static_cast<Impl*>(self);
      if (data == nullptr) return;
      // VTK's text is "ERROR: In FILE, line N\nCLASS (ADDRESS): message":
      // keep the message.
      std::string text = static_cast<const char*>(data);
      if (text.rfind("ERROR: In ", 0) == 0 && text.find('\n') != std::string::npos) text = text.substr(text.find('\n') + 1);
      const std::size_t colon = text.find("): ");
      if (colon != std::string::npos && text.find(" (0x") < colon) text = text.substr(colon + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
      if (!impl->errors.empty()) impl->errors += "\n";
      impl->errors += text;
    });
    for (const Stage& s : stages) s.algorithm->AddObserver(vtkCommand::ErrorEvent, errorObserver);
  }
};

ShadowPipeline::ShadowPipeline() : impl_(std::make_unique<Impl>()) {}
ShadowPipeline::~ShadowPipeline() = default;

void ShadowPipeline::clearAbort() {
  impl_->abortRequested = false;
  for (const Stage& s : impl_->stages) s.algorithm->AbortExecuteOff();
}

void ShadowPipeline::requestAbort() {
  impl_->abortRequested = true;
  for (const Stage& s : impl_->stages) s.algorithm->AbortExecuteOn();
}

vtkPenumbraShadowState* ShadowPipeline::state() const {
  return impl_->haveResult ? impl_->index->GetShadowState() : nullptr;
}

vtkPenumbraSceneHandle* ShadowPipeline::sceneHandle() const {
  return impl_->haveResult ? vtkPenumbraSceneHandle::GetFromData(impl_->source->GetPolygonsOutput()) : nullptr;
}

void ShadowPipeline::setMeshingRequest(const std::string& lights, const std::string& receivers, bool boundariesOnly) {
  impl_->index->SetLightSubset(lights.c_str());
  impl_->index->SetReceiverSubset(receivers.c_str());
  impl_->index->SetBoundariesOnly(boundariesOnly);
}

FrameResult ShadowPipeline::compute(const std::string& fileName, int frame, const ObjectOffsets& offsets,
                                    double refinementTolerance, bool luminance, const ProgressCallback& progress) {
  Impl& p = *impl_;
  FrameResult result;
  result.fileName = fileName;
  result.frame = frame;
  result.luminance = luminance;
  p.errors.clear();
  p.progress = progress;
  p.haveResult = false;
  const auto started = std::chrono::steady_clock::now();
  try {
    p.source->SetFileName(fileName.c_str());
    p.source->UpdateInformation();
    result.frameCount = p.source->GetNumberOfFrames();
    if (result.frameCount <= 0) {
      result.error = p.errors.empty() ? "cannot read scene '" + fileName + "'" : p.errors;
      p.progress = nullptr;
      return result;
    }
    if (frame < 0 || frame >= result.frameCount) {
      result.error = "frame " + std::to_string(frame) + " is outside 0.." + std::to_string(result.frameCount - 1);
      p.progress = nullptr;
      return result;
    }
    p.source->SetFrame(frame);
    // Offsets: only the changed ones touch the source (no change, no
    // re-execution); a refused one fails the compute.
    for (int object = 0; object < p.source->GetNumberOfObjects(); ++object) {
      double current[5];
      if (offsets.count(object) == 0 && p.source->GetObjectOffset(object, current))
        p.source->SetObjectOffset(object, 0, 0, 0, 0, 1);
    }
    for (const auto& [object, o] : offsets) {
      if (!p.source->SetObjectOffset(object, o.translate[0], o.translate[1], o.translate[2], o.rotateZDegrees,
                                     o.scale)) {
        result.error = p.errors.empty() ? "cannot move object " + std::to_string(object) : p.errors;
        p.progress = nullptr;
        return result;
      }
    }
    result.offsets = offsets;
    p.irradiance->SetRefinementTolerance(refinementTolerance);
    p.irradiance->SetLightsInLuminance(luminance);

    vtkPenumbraShadowState* state = p.index->GetShadowState();
    const int buildsBefore = state->GetNumberOfFullBuilds();
    const int updatesBefore = state->GetNumberOfUpdates();
    p.irradiance->Update();
    p.volumes->Update();
    if (p.abortRequested) {
      // An aborted stage leaves its outputs empty; run every stage again next time.
      for (const Stage& s : p.stages) s.algorithm->Modified();
      result.cancelled = true;
      p.progress = nullptr;
      return result;
    }
    vtkPenumbraSceneHandle* scene = vtkPenumbraSceneHandle::GetFromData(p.source->GetPolygonsOutput());
    if (!state->HasSolution() || scene == nullptr || p.irradiance->GetOutput()->GetNumberOfCells() == 0) {
      result.error = p.errors.empty() ? "the pipeline produced no mesh for '" + fileName + "'" : p.errors;
      for (const Stage& s : p.stages) s.algorithm->Modified();
      p.progress = nullptr;
      return result;
    }
    result.polygonCount = scene->GetNumberOfPolygons();
    result.lightCount = scene->GetNumberOfLights();
    if (scene->GetScene() != nullptr) {
      const auto& objects = scene->GetScene()->objects;
      for (std::size_t i = 0; i < objects.size(); ++i)
        if (objects[i].dynamic) result.dynamicObjects.emplace_back(static_cast<int>(i), objects[i].name);
    }
    result.polygons = copyOf(p.source->GetPolygonsOutput());
    result.lights = copyOf(p.source->GetLightsOutput());
    result.litMesh = copyOf(p.irradiance->GetOutput());
    result.edges = copyOf(p.update->GetEdgesOutput());
    result.modifiedRegions = copyOf(p.update->GetModifiedRegionsOutput());
    result.surfaces = copyOf(p.index->GetSurfacesOutput());
    result.grid = copyOf(p.index->GetGridOutput());
    result.motionVolumes = copyOf(p.volumes->GetOutput());

    result.fullBuild = state->GetNumberOfFullBuilds() > buildsBefore;
    result.changed = result.fullBuild || state->GetNumberOfUpdates() > updatesBefore;
    result.incremental = state->GetLastUpdateIncremental();
    result.reason = state->GetLastUpdateReason();
    result.solutionSeconds = state->GetLastUpdateSeconds();
    result.facesModified = p.update->GetLastUpdateFacesModified();
    result.facesReevaluated = p.update->GetLastUpdateFacesReevaluated();
    result.maximumIrradiance = p.irradiance->GetMaximumIrradiance();
    result.sceneAnalysis = (p.index->GetBoundariesOnly() ? "boundaries-only preview: not exact inside penumbrae\n" : "") +
                           sceneAnalysisText(state->GetSolution()->mesher());
    result.ok = true;
    p.haveResult = true;
  } catch (const std::exception& e) {
    result.error = e.what();
    for (const Stage& s : p.stages) s.algorithm->Modified();
  }
  result.pipelineSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  p.progress = nullptr;
  return result;
}

}  // namespace penumbra::gui
