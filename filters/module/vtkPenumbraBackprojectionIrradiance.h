/**
 * @class   vtkPenumbraBackprojectionIrradiance
 * @brief   exact irradiance on the discontinuity mesh, refined to a tolerance
 *
 * vtkPenumbraBackprojectionIrradiance takes the mesh of vtkPenumbraMeshUpdate
 * (output 0; it finds the solution through the vtkPenumbraShadowState the
 * mesh carries) and produces the lit mesh for display and analysis: every
 * face's triangles refined until linear interpolation of their exact corner
 * values reproduces the exact irradiance to RefinementTolerance
 * (algorithms/meshing/Refinement.h), every vertex evaluated exactly from its
 * face's backprojection. The output is the contract's frame_KKKK.vtp: point
 * data `Irradiance` (Float64, W/m^2, all lights), cell data `PolygonId` and
 * `FaceId` (Int64); points are not shared between polygons.
 *
 * Changing RefinementTolerance (or LightsInLuminance) re-executes this filter
 * only: the mesh upstream is not recomputed.
 *
 * Units (shared/scene-format.md §1): a light's `radiance` is in
 * W sr^-1 m^-2, and the values are irradiance in W/m^2. When the scene's
 * numbers are luminances in cd/m^2 instead, the same numbers are illuminance
 * in lux: set LightsInLuminance and the output also has point data
 * `Illuminance` (lux, the same values, made the active scalars).
 *
 * Progress is reported before and after refinement; AbortExecute is checked
 * between the steps (an aborted execution leaves its output empty).
 *
 * @sa
 * vtkPenumbraMeshUpdate vtkPenumbraShadowState
 */

#ifndef vtkPenumbraBackprojectionIrradiance_h
#define vtkPenumbraBackprojectionIrradiance_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PENUMBRAFILTERS_EXPORT vtkPenumbraBackprojectionIrradiance : public vtkPolyDataAlgorithm
{
public:
  static vtkPenumbraBackprojectionIrradiance* New();
  vtkTypeMacro(vtkPenumbraBackprojectionIrradiance, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Largest linear-interpolation error allowed inside a face, relative to
   * the frame's maximum irradiance over the mesh vertices. Default is 0.01
   * (1 %). 0: no refinement (the faces' constrained triangulation).
   */
  vtkSetClampMacro(RefinementTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(RefinementTolerance, double);
  ///@}

  ///@{
  /**
   * Whether the scene's light values are luminances (cd/m^2): then the
   * output also carries `Illuminance` (lux). Default is false.
   */
  vtkSetMacro(LightsInLuminance, bool);
  vtkGetMacro(LightsInLuminance, bool);
  vtkBooleanMacro(LightsInLuminance, bool);
  ///@}

  ///@{
  /**
   * Of the last execution: the maximum irradiance over the unrefined mesh's
   * vertices (W/m^2), the vertices added by refinement, and the faces still
   * over the tolerance (at the refinement caps).
   */
  vtkGetMacro(MaximumIrradiance, double);
  vtkGetMacro(NumberOfSteinerPoints, vtkIdType);
  vtkGetMacro(NumberOfFacesOverTolerance, int);
  ///@}

protected:
  vtkPenumbraBackprojectionIrradiance();
  ~vtkPenumbraBackprojectionIrradiance() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double RefinementTolerance;
  bool LightsInLuminance;
  double MaximumIrradiance;
  vtkIdType NumberOfSteinerPoints;
  int NumberOfFacesOverTolerance;

private:
  vtkPenumbraBackprojectionIrradiance(const vtkPenumbraBackprojectionIrradiance&) = delete;
  void operator=(const vtkPenumbraBackprojectionIrradiance&) = delete;
};

#endif
