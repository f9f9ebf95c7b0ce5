/**
 * @class   vtkPenumbraSceneSource
 * @brief   reads a Penumbra scene file and produces one of its frames
 *
 * vtkPenumbraSceneSource is the first stage of a Penumbra pipeline (no input
 * port). It loads a contract scene file (shared/scene-format.md §1; mesh
 * files through vtkPenumbraMeshFileReader) and produces frame Frame:
 *
 * - output 0: every scene polygon of the frame, in world coordinates, as a
 *   polygon cell in PolygonId order, with cell data `PolygonId` (Int64),
 *   `ObjectId`, `Dynamic` (Int32) and cell normals (the front side);
 * - output 1: the lights as polygons with cell data `LightId` (Int32) and
 *   `Radiance` (Float64).
 *
 * Both outputs carry a vtkPenumbraSceneHandle (key
 * vtkPenumbraSceneHandle::SCENE() in the data object's information): the
 * loaded scene and the frame's geometry, for the filters downstream.
 *
 * The file is read only when FileName changes (or after a failed read); a
 * change of Frame only places the objects at their poses of that frame and
 * shares the loaded scene, so that downstream filters see the same scene at
 * another frame and may update incrementally. RequestInformation reports the
 * number of frames (GetNumberOfFrames()).
 *
 * SetObjectOffset() moves a dynamic object away from its pose of Frame (an
 * interactive nudge or drag): the output geometry is then the frame's poses
 * with the offsets applied on top, still of the same loaded scene, so that
 * downstream filters update incrementally (ShadowSolution::update finds the
 * moved objects by comparing vertices). Such a geometry is not a frame of the
 * file: its frame number (vtkPenumbraSceneHandle::GetFrame(), and so that of
 * the shadow state and the mesh) is a label >= GetNumberOfFrames(), one per
 * distinct (Frame, offsets), which is what tells a state that the geometry
 * changed; vtkPenumbraSceneHandle::GetPoseFrame() says which frame's poses
 * it starts from. Loading another file drops the offsets.
 *
 * Loader warnings (unknown members, an open scene, ...) are reported with
 * vtkWarningMacro; a refused file or a frame out of range with
 * vtkErrorMacro (the request fails, the outputs stay empty).
 *
 * @sa
 * vtkPenumbraSceneHandle vtkPenumbraSurfaceIndex vtkPenumbraMeshFileReader
 */

#ifndef vtkPenumbraSceneSource_h
#define vtkPenumbraSceneSource_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#ifndef __VTK_WRAP__
#include <array>  // For the offsets
#include <map>    // For the offsets
#include <memory> // For std::shared_ptr
#include <string> // For the loaded file name
namespace penumbra
{
struct Scene;
}
#endif

class vtkPenumbraSceneHandle;

class PENUMBRAFILTERS_EXPORT vtkPenumbraSceneSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPenumbraSceneSource* New();
  vtkTypeMacro(vtkPenumbraSceneSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The scene file (`*.scene.json`). Default is nullptr (the request fails).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The frame to produce, 0 to GetNumberOfFrames() - 1. Default is 0.
   */
  vtkSetClampMacro(Frame, int, 0, VTK_INT_MAX);
  vtkGetMacro(Frame, int);
  ///@}

  /**
   * The scene's number of frames (1 for a static scene), known after
   * UpdateInformation(); 0 before or when the file cannot be read.
   */
  int GetNumberOfFrames();

  /**
   * Moves dynamic object `objectIndex` (its ObjectId, the index into the
   * scene file's objects) away from its pose of Frame: a uniform scale by
   * `scale` and a turn of `rotateZDegrees` (counter-clockwise seen from +z)
   * about the vertical axis, both about the centre of the bounding box of
   * the object at that pose, then a translation by (tx, ty, tz) metres (the
   * contract's order: scale, rotate, translate). The offset stays for every
   * Frame until changed. Default: no offset; an identity offset (0 0 0 0 1)
   * removes it. Loads FileName when it is not loaded yet (the object must be
   * checked). A static or unknown object, a scale <= 0, a non-finite value
   * or a file that cannot be read is reported with vtkErrorMacro and leaves
   * the offsets as they were; returns false then. Modified() only on a
   * change.
   */
  bool SetObjectOffset(int objectIndex, double tx, double ty, double tz, double rotateZDegrees, double scale);

  /**
   * The offset of object `objectIndex` as {tx, ty, tz, rotateZDegrees,
   * scale}; false (and the identity) when it has none.
   */
  bool GetObjectOffset(int objectIndex, double offset[5]);

  /**
   * Removes every offset (the outputs are the file's frames again).
   * Modified() only when there was one.
   */
  void ClearObjectOffsets();

  /**
   * The scene's number of objects (ObjectIds 0 to this - 1), known after
   * UpdateInformation(); 0 before or when the file cannot be read.
   */
  int GetNumberOfObjects();

  /**
   * How many objects are moved off their poses.
   */
  int GetNumberOfObjectOffsets() const;

  /**
   * How many times the file has been read.
   */
  vtkGetMacro(NumberOfLoads, int);

  ///@{
  /**
   * The outputs: scene polygons (port 0) and lights (port 1).
   */
  vtkPolyData* GetPolygonsOutput() { return this->GetOutput(0); }
  vtkPolyData* GetLightsOutput() { return this->GetOutput(1); }
  ///@}

protected:
  vtkPenumbraSceneSource();
  ~vtkPenumbraSceneSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName;
  int Frame;
  int NumberOfLoads;

private:
  vtkPenumbraSceneSource(const vtkPenumbraSceneSource&) = delete;
  void operator=(const vtkPenumbraSceneSource&) = delete;

  /// Loads FileName unless it is the file already loaded; false (reported)
  /// on failure.
  bool EnsureLoaded();

#ifndef __VTK_WRAP__
  std::shared_ptr<const penumbra::Scene> Scene;
  std::string LoadedFileName;
  /// Object index -> {tx, ty, tz, rotateZDegrees, scale}, none the identity.
  std::map<int, std::array<double, 5>> ObjectOffsets;
  /// Counts the changes of ObjectOffsets.
  unsigned long OffsetRevision = 0;
  /// The label of the last offset geometry produced, and what it was for.
  int LastOffsetFrame = -1;
  unsigned long LastOffsetRevision = 0;
  std::string LastOffsetFile;
  int LastOffsetLabel = -1;
  int OffsetGeometries = 0; // labels handed out for this file
#endif
};

#endif
