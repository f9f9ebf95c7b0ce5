#include "vtkPenumbraBackprojectionIrradiance.h"

#include "PenumbraMeshIO.h"
#include "vtkPenumbraSceneHandle.h"
#include "vtkPenumbraShadowState.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include "scene/SceneError.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <exception>

#include "meshing/Refinement.h"

vtkStandardNewMacro(vtkPenumbraBackprojectionIrradiance);

vtkPenumbraBackprojectionIrradiance::vtkPenumbraBackprojectionIrradiance()
  : RefinementTolerance(0.01)
  , LightsInLuminance(false)
  , MaximumIrradiance(0.0)
  , NumberOfSteinerPoints(0)
  , NumberOfFacesOverTolerance(0)
{
}

vtkPenumbraBackprojectionIrradiance::~vtkPenumbraBackprojectionIrradiance() = default;

int vtkPenumbraBackprojectionIrradiance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPenumbraSceneHandle::AttachToData(output, nullptr);
  vtkPenumbraShadowState::AttachToData(output, nullptr);
  this->MaximumIrradiance = 0.0;
  this->NumberOfSteinerPoints = 0;
  this->NumberOfFacesOverTolerance = 0;

  vtkPenumbraShadowState* state = vtkPenumbraShadowState::GetFromData(input);
  if (!state || !state->HasSolution())
  {
    if (input && input->GetNumberOfElements(vtkDataObject::CELL) > 0)
    {
      vtkErrorMacro(<< "the input carries no Penumbra shadow state (connect "
                       "vtkPenumbraMeshUpdate)");
      return 0;
    }
    return 1; // an empty input (an upstream abort, say): an empty output, quietly
  }
  vtkPenumbraSceneHandle* scene = vtkPenumbraSceneHandle::GetFromData(input);
  if (scene && scene->GetFrame() != state->GetFrame())
  {
    vtkErrorMacro(<< "the shadow state is at frame " << state->GetFrame() << ", the input at frame "
                  << scene->GetFrame() << " (update the pipeline from its source)");
    return 0;
  }

  this->UpdateProgress(0.05);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  penumbra::RefinementOptions options;
  options.tolerance = this->RefinementTolerance;
  options.progress = [this](double done) {
    this->UpdateProgress(0.05 + 0.75 * done);
    return !this->GetAbortExecute();
  };
  penumbra::RefinedLighting lit;
  try
  {
    lit = state->Lighting(options);
  }
  catch (const penumbra::OperationCancelled&)
  {
    return 1; // aborted: an empty output
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "refinement failed: " << e.what());
    return 0;
  }
  this->UpdateProgress(0.8);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  output->ShallowCopy(penumbra::litMeshPolyData(lit.triangles));
  if (this->LightsInLuminance)
  {
    vtkNew<vtkDoubleArray> illuminance;
    illuminance->DeepCopy(output->GetPointData()->GetArray("Irradiance"));
    illuminance->SetName("Illuminance");
    output->GetPointData()->AddArray(illuminance);
    output->GetPointData()->SetActiveScalars("Illuminance");
  }
  vtkPenumbraSceneHandle::AttachToData(output, scene);
  vtkPenumbraShadowState::AttachToData(output, state);

  this->MaximumIrradiance = lit.stats.maximumIrradiance;
  this->NumberOfSteinerPoints = static_cast<vtkIdType>(lit.stats.steinerPoints);
  this->NumberOfFacesOverTolerance = lit.stats.facesOverTolerance;
  if (lit.stats.nonFiniteVertices > 0)
  {
    vtkWarningMacro(<< lit.stats.nonFiniteVertices
                    << " vertices have a non-finite irradiance (a backprojection could not be "
                       "rebuilt there)");
  }
  return 1;
}

void vtkPenumbraBackprojectionIrradiance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RefinementTolerance: " << this->RefinementTolerance << "\n";
  os << indent << "LightsInLuminance: " << this->LightsInLuminance << "\n";
  os << indent << "MaximumIrradiance: " << this->MaximumIrradiance << "\n";
  os << indent << "NumberOfSteinerPoints: " << this->NumberOfSteinerPoints << "\n";
  os << indent << "NumberOfFacesOverTolerance: " << this->NumberOfFacesOverTolerance << "\n";
}
