#include "vtkPenumbraSceneSource.h"

#include "PenumbraPipelineData.h"
#include "PenumbraSceneIO.h"
#include "vtkPenumbraSceneHandle.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>
#include <exception>

#include "scene/PolygonPlane.h"
#include "scene/Scene.h"

namespace
{
using Offset = std::array<double, 5>; // tx, ty, tz, rotateZDegrees, scale

bool isIdentity(const Offset& o)
{
  return o[0] == 0.0 && o[1] == 0.0 && o[2] == 0.0 && std::fmod(o[3], 360.0) == 0.0 && o[4] == 1.0;
}

/// Frame k of `scene` with the offsets applied on top of the poses; each
/// moved polygon is placed as Scene::frame places it (the whole object's
/// points at once, so the default pivot is the object's box centre; then
/// projected onto its plane).
penumbra::FrameGeometry offsetFrame(
  const penumbra::Scene& scene, int k, const std::map<int, Offset>& offsets)
{
  penumbra::FrameGeometry geometry = scene.frame(k);
  for (const auto& [objectIndex, o] : offsets)
  {
    const penumbra::SceneObject& object = scene.objects[static_cast<std::size_t>(objectIndex)];
    const std::vector<std::vector<penumbra::Vec3>> placed = object.placedPolygons(k);
    std::vector<penumbra::Vec3> points;
    for (const auto& polygon : placed)
    {
      points.insert(points.end(), polygon.begin(), polygon.end());
    }
    penumbra::RigidScaleTransform transform;
    transform.scale = penumbra::Vec3(o[4], o[4], o[4]);
    transform.rotationAxis = penumbra::Vec3(0.0, 0.0, 1.0);
    transform.rotationDegrees = o[3];
    transform.translate = penumbra::Vec3(o[0], o[1], o[2]);
    points = transform.apply(points);
    std::size_t next = 0;
    for (penumbra::ScenePolygon& polygon : geometry.polygons)
    {
      if (polygon.objectIndex != objectIndex)
      {
        continue;
      }
      const std::size_t n = placed[static_cast<std::size_t>(polygon.indexInObject)].size();
      const std::vector<penumbra::Vec3> moved(points.begin() + static_cast<std::ptrdiff_t>(next),
        points.begin() + static_cast<std::ptrdiff_t>(next + n));
      next += n;
      const penumbra::PolygonPlane plane = penumbra::polygonPlane(moved);
      polygon.vertices = penumbra::projectOntoPlane(moved, plane);
      polygon.normal = plane.normal;
      polygon.centroid = plane.centroid;
      polygon.bounds = penumbra::Box3{};
      for (const penumbra::Vec3& v : polygon.vertices)
      {
        polygon.bounds.add(v);
      }
    }
  }
  return geometry;
}
}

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
    // Offsets name objects of the file they were set for.
    if (!this->ObjectOffsets.empty())
    {
      this->ObjectOffsets.clear();
      ++this->OffsetRevision;
    }
    this->OffsetGeometries = 0;
    this->LastOffsetFrame = -1;
    ++this->NumberOfLoads;
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
}

bool vtkPenumbraSceneSource::SetObjectOffset(
  int objectIndex, double tx, double ty, double tz, double rotateZDegrees, double scale)
{
  if (!this->EnsureLoaded())
  {
    vtkErrorMacro(<< "SetObjectOffset: no scene loaded");
    return false;
  }
  const int objects = static_cast<int>(this->Scene->objects.size());
  if (objectIndex < 0 || objectIndex >= objects)
  {
    vtkErrorMacro(<< "SetObjectOffset: no object " << objectIndex << " (the scene has " << objects
                  << (objects == 1 ? " object)" : " objects)"));
    return false;
  }
  const penumbra::SceneObject& object = this->Scene->objects[static_cast<std::size_t>(objectIndex)];
  if (!object.dynamic)
  {
    vtkErrorMacro(<< "SetObjectOffset: object " << objectIndex << " (" << object.name
                  << ") is static: only dynamic objects move");
    return false;
  }
  const Offset offset{ tx, ty, tz, rotateZDegrees, scale };
  for (double v : offset)
  {
    if (!std::isfinite(v))
    {
      vtkErrorMacro(<< "SetObjectOffset: object " << objectIndex << ": non-finite offset");
      return false;
    }
  }
  if (!(scale > 0.0))
  {
    vtkErrorMacro(<< "SetObjectOffset: object " << objectIndex << ": scale " << scale
                  << " is not positive");
    return false;
  }
  const auto it = this->ObjectOffsets.find(objectIndex);
  if (isIdentity(offset))
  {
    if (it == this->ObjectOffsets.end())
    {
      return true;
    }
    this->ObjectOffsets.erase(it);
  }
  else
  {
    if (it != this->ObjectOffsets.end() && it->second == offset)
    {
      return true;
    }
    this->ObjectOffsets[objectIndex] = offset;
  }
  ++this->OffsetRevision;
  this->Modified();
  return true;
}

bool vtkPenumbraSceneSource::GetObjectOffset(int objectIndex, double offset[5])
{
  const auto it = this->ObjectOffsets.find(objectIndex);
  const Offset value = it == this->ObjectOffsets.end() ? Offset{ 0, 0, 0, 0, 1 } : it->second;
  for (int i = 0; i < 5; ++i)
  {
    offset[i] = value[static_cast<std::size_t>(i)];
  }
  return it != this->ObjectOffsets.end();
}

void vtkPenumbraSceneSource::ClearObjectOffsets()
{
  if (this->ObjectOffsets.empty())
  {
    return;
  }
  this->ObjectOffsets.clear();
  ++this->OffsetRevision;
  this->Modified();
}

int vtkPenumbraSceneSource::GetNumberOfObjects()
{
  return this->Scene && this->FileName && this->LoadedFileName == this->FileName
    ? static_cast<int>(this->Scene->objects.size())
    : 0;
}

int vtkPenumbraSceneSource::GetNumberOfObjectOffsets() const
{
  return static_cast<int>(this->ObjectOffsets.size());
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

  std::shared_ptr<const penumbra::FrameGeometry> frame;
  if (this->ObjectOffsets.empty())
  {
    frame = std::make_shared<const penumbra::FrameGeometry>(this->Scene->frame(this->Frame));
  }
  else
  {
    // A label per distinct (Frame, offsets), past the file's frames: a
    // shadow state sees another frame (and updates) exactly when the
    // geometry changed.
    if (this->LastOffsetFrame != this->Frame || this->LastOffsetRevision != this->OffsetRevision ||
      this->LastOffsetFile != this->LoadedFileName)
    {
      this->LastOffsetFrame = this->Frame;
      this->LastOffsetRevision = this->OffsetRevision;
      this->LastOffsetFile = this->LoadedFileName;
      this->LastOffsetLabel = frames + this->OffsetGeometries++;
    }
    penumbra::FrameGeometry geometry = offsetFrame(*this->Scene, this->Frame, this->ObjectOffsets);
    geometry.frame = this->LastOffsetLabel;
    frame = std::make_shared<const penumbra::FrameGeometry>(std::move(geometry));
  }
  polygons->ShallowCopy(penumbra::scenePolygonsPolyData(*this->Scene, *frame));
  lights->ShallowCopy(penumbra::lightsPolyData(*this->Scene));

  vtkNew<vtkPenumbraSceneHandle> handle;
  handle->Set(this->Scene, std::move(frame), this->Frame);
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
  os << indent << "ObjectOffsets: " << this->ObjectOffsets.size() << "\n";
  for (const auto& [objectIndex, o] : this->ObjectOffsets)
  {
    os << indent.GetNextIndent() << "object " << objectIndex << ": translate " << o[0] << " " << o[1]
       << " " << o[2] << ", rotate z " << o[3] << " deg, scale " << o[4] << "\n";
  }
}
