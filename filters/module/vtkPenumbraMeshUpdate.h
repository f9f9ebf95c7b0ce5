/**
 * @class   vtkPenumbraMeshUpdate
 * @brief   the discontinuity mesh of the requested frame, updated incrementally
 *
 * vtkPenumbraMeshUpdate produces the complete discontinuity mesh of the
 * frame its input is at, keeping the solution (a vtkPenumbraShadowState)
 * across executions: between successive requested frames of the same scene
 * it takes the paper's incremental update (ShadowSolution::update), and
 * builds from scratch when the scene changes (another file or another
 * load).
 *
 * Input: output 0 of vtkPenumbraSurfaceIndex (the usual pipeline; the mesh
 * then shares the index's state, so the solution is computed once, by
 * whichever of the two runs first), or the scene polygons of
 * vtkPenumbraSceneSource directly (the filter then holds its own state with
 * the default grid resolution).
 *
 * Outputs:
 * - output 0: the mesh, every face triangulated, as the contract's
 *   frame_KKKK.vtp (PenumbraMeshIO.h): point data `Irradiance` at the
 *   corners (exact), cell data `PolygonId`, `FaceId` (Int64);
 * - output 1: the mesh edges as the contract's frame_KKKK_edges.vtp: line
 *   cells with `EventType`, `LightId` (Int32) and `PolygonId`;
 * - output 2: the modified regions R2d of the last update, one polygon per
 *   convex piece, with `PolygonId` (the receiver) and `LightId`.
 *
 * The outputs carry the scene handle and the shadow state, for
 * vtkPenumbraBackprojectionIrradiance and vtkPenumbraMotionVolume.
 *
 * Progress is reported between the steps; AbortExecute is checked between
 * them: an aborted execution leaves its outputs empty (call Modified() to
 * run it again).
 *
 * @sa
 * vtkPenumbraSurfaceIndex vtkPenumbraBackprojectionIrradiance vtkPenumbraShadowState
 */

#ifndef vtkPenumbraMeshUpdate_h
#define vtkPenumbraMeshUpdate_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For the last update's reason

class vtkPenumbraShadowState;

class PENUMBRAFILTERS_EXPORT vtkPenumbraMeshUpdate : public vtkPolyDataAlgorithm
{
public:
  static vtkPenumbraMeshUpdate* New();
  vtkTypeMacro(vtkPenumbraMeshUpdate, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Whether output 0 holds the lit triangulated mesh (default on). Off, it
   * carries only the scene and the shadow state, for a downstream
   * vtkPenumbraBackprojectionIrradiance that lights the mesh itself (what
   * penumbra-batch does: the unrefined lighting is then not computed).
   */
  vtkSetMacro(GenerateMesh, bool);
  vtkGetMacro(GenerateMesh, bool);
  vtkBooleanMacro(GenerateMesh, bool);
  ///@}

  ///@{
  /**
   * The last change of the mesh (as of the last execution): whether it went
   * the incremental way, why not when it did not, its wall time (seconds),
   * and the faces it modified and re-evaluated (0 for a full build).
   */
  vtkGetMacro(LastUpdateIncremental, bool);
  const char* GetLastUpdateReason() const { return this->LastUpdateReason.c_str(); }
  vtkGetMacro(LastUpdateSeconds, double);
  vtkGetMacro(LastUpdateFacesModified, int);
  vtkGetMacro(LastUpdateFacesReevaluated, int);
  ///@}

  /**
   * The frame of the outputs (-1 before any execution).
   */
  vtkGetMacro(Frame, int);

  /**
   * The state the last execution used: the input's, or this filter's own
   * (nullptr before any execution).
   */
  vtkPenumbraShadowState* GetShadowState();

  ///@{
  /**
   * The outputs: mesh (port 0), edges (port 1), modified regions (port 2).
   */
  vtkPolyData* GetMeshOutput() { return this->GetOutput(0); }
  vtkPolyData* GetEdgesOutput() { return this->GetOutput(1); }
  vtkPolyData* GetModifiedRegionsOutput() { return this->GetOutput(2); }
  ///@}

protected:
  vtkPenumbraMeshUpdate();
  ~vtkPenumbraMeshUpdate() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool GenerateMesh = true;
  bool LastUpdateIncremental;
  std::string LastUpdateReason;
  double LastUpdateSeconds;
  int LastUpdateFacesModified;
  int LastUpdateFacesReevaluated;
  int Frame;
  vtkPenumbraShadowState* OwnState;  // used when the input brings none
  vtkPenumbraShadowState* UsedState; // not referenced: the input's or OwnState

private:
  vtkPenumbraMeshUpdate(const vtkPenumbraMeshUpdate&) = delete;
  void operator=(const vtkPenumbraMeshUpdate&) = delete;
};

#endif
