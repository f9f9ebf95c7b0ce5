#include "vtkPenumbraSurfaceIndex.h"

#include "PenumbraPipelineData.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPenumbraShadowState.h"

#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include "scene/SceneError.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <exception>

#include "meshing/ShadowSolution.h"

vtkStandardNewMacro(vtkPenumbraSurfaceIndex);

vtkPenumbraSurfaceIndex::vtkPenumbraSurfaceIndex()
  : ShadowState(vtkPenumbraShadowState::New())
{
  this->GridResolution[0] = this->GridResolution[1] = this->GridResolution[2] = 15;
  this->SetNumberOfOutputPorts(2);
}

vtkPenumbraSurfaceIndex::~vtkPenumbraSurfaceIndex()
{
  this->ShadowState->Delete();
  this->SetLightSubset(nullptr);
  this->SetReceiverSubset(nullptr);
}

vtkPenumbraShadowState* vtkPenumbraSurfaceIndex::GetShadowState()
{
  return this->ShadowState;
}

vtkImageData* vtkPenumbraSurfaceIndex::GetGridOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkPenumbraSurfaceIndex::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkPenumbraSurfaceIndex::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The grid's extent is known from the resolution; its origin and spacing
  // (the scene's bounds) come with the data.
  vtkInformation* gridInfo = outputVector->GetInformationObject(1);
  const int extent[6] = { 0, this->GridResolution[0], 0, this->GridResolution[1], 0,
    this->GridResolution[2] };
  gridInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  return 1;
}

int vtkPenumbraSurfaceIndex::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* surfaces = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* grid = vtkImageData::GetData(outputVector, 1);
  for (vtkDataObject* out : { static_cast<vtkDataObject*>(surfaces), static_cast<vtkDataObject*>(grid) })
  {
    vtkPenumbraSceneHandle::AttachToData(out, nullptr);
    vtkPenumbraShadowState::AttachToData(out, nullptr);
  }

  vtkPenumbraSceneHandle* scene = vtkPenumbraSceneHandle::GetFromData(input);
  if (!scene || !scene->HasScene())
  {
    if (input && input->GetNumberOfElements(vtkDataObject::CELL) > 0)
    {
      vtkErrorMacro(<< "the input carries no Penumbra scene (connect vtkPenumbraSceneSource)");
      return 0;
    }
    return 1; // an empty input (an upstream abort, say): empty outputs, quietly
  }

  this->ShadowState->SetGridResolution(this->GridResolution);
  this->ShadowState->SetSceneAnalysis(this->SceneAnalysis);
  this->ShadowState->SetBoundariesOnly(this->BoundariesOnly);
  this->ShadowState->SetKeepIncrementalStructures(this->KeepIncrementalStructures);
  this->ShadowState->SetIncrementalUpdates(this->IncrementalUpdates);
  this->ShadowState->SetSeedBackprojections(this->SeedBackprojections);
  this->ShadowState->SetLightSubset(this->LightSubset);
  this->ShadowState->SetReceiverSubset(this->ReceiverSubset);
  this->UpdateProgress(0.05);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  try
  {
    // Progress from inside the long full build, which stops when aborted.
    this->ShadowState->Advance(*scene, [this](double done) {
      this->UpdateProgress(0.05 + 0.8 * done);
      return !this->GetAbortExecute();
    });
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
  this->UpdateProgress(0.9);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  const penumbra::DiscontinuityMesher& mesher = this->ShadowState->GetSolution()->mesher();
  surfaces->ShallowCopy(penumbra::surfacesPolyData(mesher));
  grid->ShallowCopy(penumbra::gridImageData(mesher.grid()));
  for (vtkDataObject* out : { static_cast<vtkDataObject*>(surfaces), static_cast<vtkDataObject*>(grid) })
  {
    vtkPenumbraSceneHandle::AttachToData(out, scene);
    vtkPenumbraShadowState::AttachToData(out, this->ShadowState);
  }
  return 1;
}

void vtkPenumbraSurfaceIndex::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridResolution: " << this->GridResolution[0] << " " << this->GridResolution[1]
     << " " << this->GridResolution[2] << "\n";
  os << indent << "SceneAnalysis: " << this->SceneAnalysis << "\n";
  os << indent << "BoundariesOnly: " << this->BoundariesOnly << "\n";
  os << indent << "KeepIncrementalStructures: " << this->KeepIncrementalStructures << "\n";
  os << indent << "IncrementalUpdates: " << this->IncrementalUpdates << "\n";
  os << indent << "SeedBackprojections: " << this->SeedBackprojections << "\n";
  os << indent << "ShadowState:\n";
  this->ShadowState->PrintSelf(os, indent.GetNextIndent());
}
