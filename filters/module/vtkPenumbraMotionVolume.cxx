#include "vtkPenumbraMotionVolume.h"

#include "PenumbraPipelineData.h"
#include "vtkPenumbraShadowState.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "meshing/UpdateReport.h"

vtkStandardNewMacro(vtkPenumbraMotionVolume);

vtkPenumbraMotionVolume::vtkPenumbraMotionVolume()
  : LastUpdateIncremental(false)
  , NumberOfVolumes(0)
{
}

vtkPenumbraMotionVolume::~vtkPenumbraMotionVolume() = default;

int vtkPenumbraMotionVolume::FillInputPortInformation(int, vtkInformation* info)
{
  // The surfaces or the mesh of a Penumbra pipeline: any data object with a state.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkPenumbraMotionVolume::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastUpdateIncremental = false;
  this->NumberOfVolumes = 0;

  vtkPenumbraShadowState* state = vtkPenumbraShadowState::GetFromData(input);
  if (!state || !state->HasSolution())
  {
    if (input && input->GetNumberOfElements(vtkDataObject::CELL) > 0)
    {
      vtkErrorMacro(<< "the input carries no Penumbra shadow state (connect "
                       "vtkPenumbraSurfaceIndex or vtkPenumbraMeshUpdate)");
      return 0;
    }
    return 1;
  }
  const penumbra::UpdateReport& report = state->GetLastReport();
  output->ShallowCopy(penumbra::motionVolumesPolyData(report));
  this->LastUpdateIncremental = report.incremental;
  this->NumberOfVolumes = static_cast<int>(report.motionVolumes.size());
  return 1;
}

void vtkPenumbraMotionVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastUpdateIncremental: " << this->LastUpdateIncremental << "\n";
  os << indent << "NumberOfVolumes: " << this->NumberOfVolumes << "\n";
}
