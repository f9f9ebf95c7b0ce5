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
#endif
};

#endif
