/**
 * @class   vtkPenumbraMotionVolume
 * @brief   the motion volume(s) of the last frame change, as polydata
 *
 * vtkPenumbraMotionVolume shows the volumes of space whose discontinuities
 * the last incremental update could change (paper §3.2): for each light, the
 * convex hull of the lines from the light through the moved objects at their
 * old and new poses (one volume, `Part` 0), or the two poses' volumes apart
 * (`Part` 1 and 2) when they overlap little. Its input is any output of
 * vtkPenumbraSurfaceIndex or vtkPenumbraMeshUpdate (a data object carrying a
 * vtkPenumbraShadowState); its output holds the volumes' boundary triangles
 * with cell data `LightId`, `Part` (Int32) and `Volume` (Float64, m^3).
 *
 * The output is empty after a full computation (the first frame, another
 * scene) and whenever the last update recomputed from scratch (then
 * GetLastUpdateIncremental() is false).
 *
 * @sa
 * vtkPenumbraMeshUpdate vtkPenumbraShadowState
 */

#ifndef vtkPenumbraMotionVolume_h
#define vtkPenumbraMotionVolume_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PENUMBRAFILTERS_EXPORT vtkPenumbraMotionVolume : public vtkPolyDataAlgorithm
{
public:
  static vtkPenumbraMotionVolume* New();
  vtkTypeMacro(vtkPenumbraMotionVolume, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Whether the update the output shows went the incremental way (false
   * before any execution).
   */
  vtkGetMacro(LastUpdateIncremental, bool);

  /**
   * How many motion volumes the output holds.
   */
  vtkGetMacro(NumberOfVolumes, int);

protected:
  vtkPenumbraMotionVolume();
  ~vtkPenumbraMotionVolume() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  bool LastUpdateIncremental;
  int NumberOfVolumes;

private:
  vtkPenumbraMotionVolume(const vtkPenumbraMotionVolume&) = delete;
  void operator=(const vtkPenumbraMotionVolume&) = delete;
};

#endif
