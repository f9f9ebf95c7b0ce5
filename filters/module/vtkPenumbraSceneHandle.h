/**
 * @class   vtkPenumbraSceneHandle
 * @brief   a loaded Penumbra scene and one of its frames, carried by data objects
 *
 * vtkPenumbraSceneHandle is how the scene travels down a Penumbra pipeline.
 * vtkPenumbraSceneSource loads a contract scene file
 * (shared/scene-format.md §1) once and, on every execution, attaches a handle
 * to the information of each of its output data objects under the key
 * SCENE(): the loaded scene (shared, never copied, never reloaded for a
 * frame change) and the world geometry of the requested frame. Downstream
 * filters read it with GetFromData(input).
 *
 * Two handles refer to the same scene exactly when IsSameSceneAs() says so:
 * a filter holding state across executions (vtkPenumbraShadowState) compares
 * scenes this way to choose between an incremental update (same scene, other
 * frame) and a full computation (another scene).
 *
 * The scene model itself (penumbra::Scene, penumbra::FrameGeometry) is C++
 * only; from Python a handle tells its file, frame and counts.
 *
 * @sa
 * vtkPenumbraSceneSource vtkPenumbraShadowState
 */

#ifndef vtkPenumbraSceneHandle_h
#define vtkPenumbraSceneHandle_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkObject.h"

#ifndef __VTK_WRAP__
#include <memory> // For std::shared_ptr
namespace penumbra
{
struct Scene;
struct FrameGeometry;
}
#endif

class vtkDataObject;
class vtkInformationObjectBaseKey;

class PENUMBRAFILTERS_EXPORT vtkPenumbraSceneHandle : public vtkObject
{
public:
  static vtkPenumbraSceneHandle* New();
  vtkTypeMacro(vtkPenumbraSceneHandle, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The key under which a handle sits in a data object's information
   * (vtkDataObject::GetInformation()).
   */
  static vtkInformationObjectBaseKey* SCENE();

  /**
   * The handle attached to `data`, nullptr when there is none (or no data).
   */
  static vtkPenumbraSceneHandle* GetFromData(vtkDataObject* data);

  /**
   * Attaches `handle` to `data` under SCENE() (nullptr removes it).
   */
  static void AttachToData(vtkDataObject* data, vtkPenumbraSceneHandle* handle);

  /**
   * Whether a scene is held.
   */
  bool HasScene() const;

  /**
   * The scene file as given to the source; "" without a scene.
   */
  const char* GetFileName() const;

  /**
   * The frame the handle's geometry is for; -1 without a scene. For a
   * geometry with objects moved off their poses
   * (vtkPenumbraSceneSource::SetObjectOffset) a label >=
   * GetNumberOfFrames(), one per distinct geometry.
   */
  int GetFrame() const;

  /**
   * The frame of the file whose poses the geometry starts from: GetFrame()
   * unless objects were moved off their poses; -1 without a scene.
   */
  int GetPoseFrame() const;

  ///@{
  /**
   * Counts of the scene (0 without a scene).
   */
  int GetNumberOfFrames() const;
  int GetNumberOfPolygons() const;
  int GetNumberOfLights() const;
  ///@}

  /**
   * The contract's scene size (diagonal over all frames), metres; 0 without
   * a scene.
   */
  double GetSceneSize() const;

  /**
   * Whether both handles hold the very same loaded scene (one load of one
   * file), whatever their frames.
   */
  bool IsSameSceneAs(const vtkPenumbraSceneHandle* other) const;

#ifndef __VTK_WRAP__
  /**
   * Sets the scene and the frame geometry (C++ only); `poseFrame` < 0 means
   * frame->frame.
   */
  void Set(std::shared_ptr<const penumbra::Scene> scene,
    std::shared_ptr<const penumbra::FrameGeometry> frame, int poseFrame = -1);
  const std::shared_ptr<const penumbra::Scene>& GetScene() const { return this->Scene; }
  const std::shared_ptr<const penumbra::FrameGeometry>& GetFrameGeometry() const
  {
    return this->FrameGeometry;
  }
#endif

protected:
  vtkPenumbraSceneHandle();
  ~vtkPenumbraSceneHandle() override;

private:
  vtkPenumbraSceneHandle(const vtkPenumbraSceneHandle&) = delete;
  void operator=(const vtkPenumbraSceneHandle&) = delete;

#ifndef __VTK_WRAP__
  std::shared_ptr<const penumbra::Scene> Scene;
  std::shared_ptr<const penumbra::FrameGeometry> FrameGeometry;
  int PoseFrame = -1;
#endif
};

#endif
