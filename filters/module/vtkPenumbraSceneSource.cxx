#include "vtkPenumbraSceneSource.h"

#include "PenumbraPipelineData.h"
#include "PenumbraSceneIO.h"
#include "vtkPenumbraSceneHandle.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <exception>

#include "scene/Scene.h"

vtkStandardNewMacro(vtkPenumbraSceneSource);

vtkPenumbraSceneSource::vtkPenumbraSceneSource()
  : FileName(nullptr)
  , Frame(0)
  , NumberOfLoads(0)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

vtkPenumbraSceneSource::~vtkPenumbraSceneSource()
{
  this->SetFileName(nullptr);
}

bool vtkPenumbraSceneSource::EnsureLoaded()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no FileName set");
    this->Scene.reset();
    this->LoadedFileName.clear();
    return false;
  }
  if (this->Scene && this->LoadedFileName == this->FileName)
  {
    return true;
  }
  this->Scene.reset();
  this->LoadedFileName.clear();
  try
  {
    penumbra::SceneLoadResult loaded = penumbra::loadSceneWithVTKMeshes(this->FileName);
    for (const std::string& warning : loaded.warnings)
    {
      vtkWarningMacro(<< warning);
    }
    this->Scene = std::make_shared<const penumbra::Scene>(std::move(loaded.scene));
    this->LoadedFileName = this->FileName;
    ++this->NumberOfLoads;
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
}

int vtkPenumbraSceneSource::GetNumberOfFrames()
{
  return this->Scene && this->FileName && this->LoadedFileName == this->FileName
    ? this->Scene->frameCount()
    : 0;
}

int vtkPenumbraSceneSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  // Reading here lets GetNumberOfFrames() answer after UpdateInformation();
  // a refused file fails the request (reported once, RequestData not run).
  return this->EnsureLoaded() ? 1 : 0;
}

int vtkPenumbraSceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* polygons = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* lights = vtkPolyData::GetData(outputVector, 1);
  vtkPenumbraSceneHandle::AttachToData(polygons, nullptr);
  vtkPenumbraSceneHandle::AttachToData(lights, nullptr);
  if (!this->EnsureLoaded())
  {
    return 0;
  }
  const int frames = this->Scene->frameCount();
  if (this->Frame >= frames)
  {
    vtkErrorMacro(<< this->FileName << ": frame " << this->Frame << " out of range (the scene has "
                  << frames << (frames == 1 ? " frame)" : " frames)"));
    return 0;
  }
  this->UpdateProgress(0.2);

  auto frame = std::make_shared<const penumbra::FrameGeometry>(this->Scene->frame(this->Frame));
  polygons->ShallowCopy(penumbra::scenePolygonsPolyData(*this->Scene, *frame));
  lights->ShallowCopy(penumbra::lightsPolyData(*this->Scene));

  vtkNew<vtkPenumbraSceneHandle> handle;
  handle->Set(this->Scene, std::move(frame));
  vtkPenumbraSceneHandle::AttachToData(polygons, handle);
  vtkPenumbraSceneHandle::AttachToData(lights, handle);
  return 1;
}

void vtkPenumbraSceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "NumberOfFrames: " << this->GetNumberOfFrames() << "\n";
  os << indent << "NumberOfLoads: " << this->NumberOfLoads << "\n";
}
