#include "vtkPenumbraMeshUpdate.h"

#include "PenumbraMeshIO.h"
#include "PenumbraPipelineData.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPenumbraShadowState.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include "scene/SceneError.h"
#include "vtkPolyData.h"

#include "meshing/Refinement.h"

#include <exception>

#include "meshing/Refinement.h"
#include "meshing/ShadowSolution.h"
#include "meshing/UpdateReport.h"

vtkStandardNewMacro(vtkPenumbraMeshUpdate);

vtkPenumbraMeshUpdate::vtkPenumbraMeshUpdate()
  : LastUpdateIncremental(false)
  , LastUpdateSeconds(0.0)
  , LastUpdateFacesModified(0)
  , LastUpdateFacesReevaluated(0)
  , Frame(-1)
  , OwnState(nullptr)
  , UsedState(nullptr)
{
  this->SetNumberOfOutputPorts(3);
}

vtkPenumbraMeshUpdate::~vtkPenumbraMeshUpdate()
{
  if (this->OwnState)
  {
    this->OwnState->Delete();
  }
}

vtkPenumbraShadowState* vtkPenumbraMeshUpdate::GetShadowState()
{
  return this->UsedState;
}

int vtkPenumbraMeshUpdate::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* outputs[3] = { vtkPolyData::GetData(outputVector, 0),
    vtkPolyData::GetData(outputVector, 1), vtkPolyData::GetData(outputVector, 2) };
  for (vtkPolyData* out : outputs)
  {
    vtkPenumbraSceneHandle::AttachToData(out, nullptr);
    vtkPenumbraShadowState::AttachToData(out, nullptr);
  }
  this->UsedState = nullptr;
  this->Frame = -1;

  vtkPenumbraSceneHandle* scene = vtkPenumbraSceneHandle::GetFromData(input);
  if (!scene || !scene->HasScene())
  {
    if (input && input->GetNumberOfElements(vtkDataObject::CELL) > 0)
    {
      vtkErrorMacro(<< "the input carries no Penumbra scene (connect vtkPenumbraSurfaceIndex "
                       "or vtkPenumbraSceneSource)");
      return 0;
    }
    return 1; // an empty input (an upstream abort, say): empty outputs, quietly
  }

  vtkPenumbraShadowState* state = vtkPenumbraShadowState::GetFromData(input);
  if (!state)
  {
    if (!this->OwnState)
    {
      this->OwnState = vtkPenumbraShadowState::New();
    }
    state = this->OwnState;
  }

  this->UpdateProgress(0.05);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  try
  {
    // Progress from inside the long full build, which stops when aborted.
    state->Advance(*scene, [this](double done) {
      this->UpdateProgress(0.05 + 0.4 * done);
      return !this->GetAbortExecute();
    }); // nothing to do when vtkPenumbraSurfaceIndex already did it
  }
  catch (const penumbra::OperationCancelled&)
  {
    return 1; // aborted (AbortExecute): empty outputs; the state starts afresh next time
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< scene->GetFileName() << ": frame " << scene->GetFrame() << ": " << e.what());
    return 0;
  }
  const penumbra::ShadowSolution& solution = *state->GetSolution();
  const penumbra::UpdateReport& report = state->GetLastReport();
  this->LastUpdateIncremental = report.incremental;
  this->LastUpdateReason = report.reason;
  this->LastUpdateSeconds = report.secondsTotal;
  this->LastUpdateFacesModified = report.facesModified;
  this->LastUpdateFacesReevaluated = report.facesReevaluated;
  this->UpdateProgress(0.5);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  // The constrained triangulation of every face, lit at its corners; kept
  // by the state across frames, so an update lights only what it changed.
  penumbra::RefinementOptions unrefined;
  unrefined.tolerance = 0.0;
  if (this->GenerateMesh)
  {
    outputs[0]->ShallowCopy(penumbra::litMeshPolyData(state->Lighting(unrefined).triangles));
  }
  this->UpdateProgress(0.8);
  if (this->GetAbortExecute())
  {
    outputs[0]->Initialize();
    return 1;
  }
  outputs[1]->ShallowCopy(
    penumbra::meshEdgesPolyData(penumbra::meshEdgeRecords(solution.mesher().meshes())));
  outputs[2]->ShallowCopy(penumbra::modifiedRegionsPolyData(report));
  for (vtkPolyData* out : outputs)
  {
    vtkPenumbraSceneHandle::AttachToData(out, scene);
    vtkPenumbraShadowState::AttachToData(out, state);
  }
  this->UsedState = state;
  this->Frame = scene->GetFrame();
  return 1;
}

void vtkPenumbraMeshUpdate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GenerateMesh: " << this->GenerateMesh << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "LastUpdateIncremental: " << this->LastUpdateIncremental << "\n";
  os << indent << "LastUpdateReason: " << this->LastUpdateReason << "\n";
  os << indent << "LastUpdateSeconds: " << this->LastUpdateSeconds << "\n";
  os << indent << "LastUpdateFacesModified: " << this->LastUpdateFacesModified << "\n";
  os << indent << "LastUpdateFacesReevaluated: " << this->LastUpdateFacesReevaluated << "\n";
}
