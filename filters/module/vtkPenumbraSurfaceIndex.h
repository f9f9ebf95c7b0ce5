/**
 * @class   vtkPenumbraSurfaceIndex
 * @brief   builds or updates the grid and the discontinuity surfaces of a frame
 *
 * vtkPenumbraSurfaceIndex takes the scene polygons of vtkPenumbraSceneSource
 * (any data object carrying a vtkPenumbraSceneHandle) and brings the
 * pipeline's vtkPenumbraShadowState, which it owns, to the input's frame:
 * the regular grid of paper §3.1 (GridResolution voxels per axis), every
 * discontinuity surface with its visible pieces, and with them the receiver
 * meshes and backprojections (the algorithms build these together, see
 * vtkPenumbraShadowState::Advance()): from scratch the first time or when
 * the scene or the resolution changed, by the incremental update when only
 * the frame changed.
 *
 * Outputs (debug views of the index):
 * - output 0: the visible pieces of the live discontinuity surfaces as line
 *   cells with `SurfaceId`, `ReceiverId`, `EventType` (the contract's
 *   numbering), `LightId`, `Dynamic`, `LightVertex`, `LightEdge`,
 *   `GeneratorVertices` (2 components) and `GeneratorEdges` (3 components)
 *   cell data, and field data `SurfaceCount`, `HiddenSurfaceCount`;
 * - output 1: the voxel grid as vtkImageData, one cell per voxel, with cell
 *   data `PolygonCount` and `SurfaceCount`.
 *
 * Both outputs carry the scene handle and the shadow state (key
 * vtkPenumbraShadowState::SHADOW_STATE()): connect output 0 to
 * vtkPenumbraMeshUpdate or vtkPenumbraMotionVolume.
 *
 * Progress is reported before and after the (long) computation; AbortExecute
 * is checked between the steps: an aborted execution leaves its outputs
 * empty (call Modified() to run it again).
 *
 * @sa
 * vtkPenumbraShadowState vtkPenumbraMeshUpdate vtkPenumbraSceneSource
 */

#ifndef vtkPenumbraSurfaceIndex_h
#define vtkPenumbraSurfaceIndex_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkImageData;
class vtkPenumbraShadowState;

class PENUMBRAFILTERS_EXPORT vtkPenumbraSurfaceIndex : public vtkPolyDataAlgorithm
{
public:
  static vtkPenumbraSurfaceIndex* New();
  vtkTypeMacro(vtkPenumbraSurfaceIndex, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Voxels per axis of the regular grid (the paper uses 15 x 15 x 15).
   * Default is 15 15 15. A change rebuilds the solution from scratch.
   */
  vtkSetVector3Macro(GridResolution, int);
  vtkGetVector3Macro(GridResolution, int);
  ///@}

  ///@{
  /**
   * Asking for less (issue 9; the defaults give the complete exact result).
   * SceneAnalysis (default on): skip the work the scene analysis proves empty
   * (same result; off only to compare). BoundariesOnly (default off): a quick
   * preview with the maximal umbra/penumbra boundaries only, not exact inside
   * penumbrae. KeepIncrementalStructures (default off): build intersection
   * and voxel surface lists even when no object is dynamic (interactive
   * editing; the app sets it). IncrementalUpdates (default on): later
   * frames are updated from this one; off (every frame built from scratch,
   * as penumbra-batch --mode full does) builds nothing only an update reads
   * (hidden surfaces, intersection and voxel surface lists, pencil
   * frontiers), which saves their memory. LightSubset / ReceiverSubset (default empty:
   * all): comma-separated light indices / PolygonIds; other lights add
   * nothing, other receivers keep their boundary and irradiance 0.
   * SeedBackprojections (default off): every face's backprojection by the
   * whole reference clipping instead of propagation across the mesh (the slow
   * path, independent of the mesh's completeness; to compare).
   * Passed to the shadow state; a change rebuilds the solution from scratch.
   */
  vtkSetMacro(SceneAnalysis, bool);
  vtkGetMacro(SceneAnalysis, bool);
  vtkSetMacro(BoundariesOnly, bool);
  vtkGetMacro(BoundariesOnly, bool);
  vtkSetMacro(KeepIncrementalStructures, bool);
  vtkGetMacro(KeepIncrementalStructures, bool);
  vtkSetMacro(IncrementalUpdates, bool);
  vtkGetMacro(IncrementalUpdates, bool);
  vtkSetMacro(SeedBackprojections, bool);
  vtkGetMacro(SeedBackprojections, bool);
  vtkSetStringMacro(LightSubset);
  vtkGetStringMacro(LightSubset);
  vtkSetStringMacro(ReceiverSubset);
  vtkGetStringMacro(ReceiverSubset);
  ///@}

  /**
   * The shadow state this filter owns and advances (never nullptr).
   */
  vtkPenumbraShadowState* GetShadowState();

  ///@{
  /**
   * The outputs: surfaces (port 0) and voxel grid (port 1).
   */
  vtkPolyData* GetSurfacesOutput() { return this->GetOutput(0); }
  vtkImageData* GetGridOutput();
  ///@}

protected:
  vtkPenumbraSurfaceIndex();
  ~vtkPenumbraSurfaceIndex() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int GridResolution[3];
  bool SceneAnalysis = true;
  bool BoundariesOnly = false;
  bool KeepIncrementalStructures = false;
  bool IncrementalUpdates = true;
  bool SeedBackprojections = false;
  char* LightSubset = nullptr;
  char* ReceiverSubset = nullptr;
  vtkPenumbraShadowState* ShadowState;

private:
  vtkPenumbraSurfaceIndex(const vtkPenumbraSurfaceIndex&) = delete;
  void operator=(const vtkPenumbraSurfaceIndex&) = delete;
};

#endif
