#include "vtkPenumbraSceneHandle.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkObjectFactory.h"

#include "scene/Scene.h"

vtkStandardNewMacro(vtkPenumbraSceneHandle);
vtkInformationKeyMacro(vtkPenumbraSceneHandle, SCENE, ObjectBase);

vtkPenumbraSceneHandle::vtkPenumbraSceneHandle() = default;
vtkPenumbraSceneHandle::~vtkPenumbraSceneHandle() = default;

vtkPenumbraSceneHandle* vtkPenumbraSceneHandle::GetFromData(vtkDataObject* data)
{
  if (!data || !data->GetInformation())
  {
    return nullptr;
  }
  return vtkPenumbraSceneHandle::SafeDownCast(data->GetInformation()->Get(SCENE()));
}

void vtkPenumbraSceneHandle::AttachToData(vtkDataObject* data, vtkPenumbraSceneHandle* handle)
{
  if (!data)
  {
    return;
  }
  if (handle)
  {
    data->GetInformation()->Set(SCENE(), handle);
  }
  else
  {
    data->GetInformation()->Remove(SCENE());
  }
}

void vtkPenumbraSceneHandle::Set(std::shared_ptr<const penumbra::Scene> scene,
  std::shared_ptr<const penumbra::FrameGeometry> frame, int poseFrame)
{
  this->Scene = std::move(scene);
  this->FrameGeometry = std::move(frame);
  this->PoseFrame = poseFrame >= 0 || !this->FrameGeometry ? poseFrame : this->FrameGeometry->frame;
  this->Modified();
}

bool vtkPenumbraSceneHandle::HasScene() const
{
  return this->Scene && this->FrameGeometry;
}

const char* vtkPenumbraSceneHandle::GetFileName() const
{
  return this->Scene ? this->Scene->filePath.c_str() : "";
}

int vtkPenumbraSceneHandle::GetFrame() const
{
  return this->FrameGeometry ? this->FrameGeometry->frame : -1;
}

int vtkPenumbraSceneHandle::GetPoseFrame() const
{
  return this->FrameGeometry ? this->PoseFrame : -1;
}

int vtkPenumbraSceneHandle::GetNumberOfFrames() const
{
  return this->Scene ? this->Scene->frameCount() : 0;
}

int vtkPenumbraSceneHandle::GetNumberOfPolygons() const
{
  return this->Scene ? this->Scene->polygonCount() : 0;
}

int vtkPenumbraSceneHandle::GetNumberOfLights() const
{
  return this->Scene ? static_cast<int>(this->Scene->lights.size()) : 0;
}

double vtkPenumbraSceneHandle::GetSceneSize() const
{
  return this->Scene ? this->Scene->size : 0.0;
}

bool vtkPenumbraSceneHandle::IsSameSceneAs(const vtkPenumbraSceneHandle* other) const
{
  return other && this->Scene && this->Scene == other->Scene;
}

void vtkPenumbraSceneHandle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->HasScene() ? this->GetFileName() : "(none)") << "\n";
  os << indent << "Frame: " << this->GetFrame() << " of " << this->GetNumberOfFrames() << "\n";
  os << indent << "PoseFrame: " << this->GetPoseFrame() << "\n";
  os << indent << "Polygons: " << this->GetNumberOfPolygons() << "\n";
  os << indent << "Lights: " << this->GetNumberOfLights() << "\n";
}
