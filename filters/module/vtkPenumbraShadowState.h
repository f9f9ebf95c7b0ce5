/**
 * @class   vtkPenumbraShadowState
 * @brief   the exact shadow solution a Penumbra pipeline keeps across executions
 *
 * vtkPenumbraShadowState holds one penumbra::ShadowSolution (the complete
 * discontinuity mesh of one frame with its grid, surfaces and per-face
 * backprojections; algorithms/meshing/ShadowSolution.h) and moves it from
 * frame to frame. It is what makes the pipeline incremental: Advance()
 *
 * - builds the solution from scratch when there is none, when the scene is
 *   another one (another load, see vtkPenumbraSceneHandle::IsSameSceneAs) or
 *   when the grid resolution changed;
 * - calls ShadowSolution::update(next) when only the frame changed (the
 *   paper's incremental update, §4);
 * - does nothing when the solution is already at the requested frame.
 *
 * vtkPenumbraSurfaceIndex owns a state (it configures the grid) and attaches
 * it, under the key SHADOW_STATE(), to the information of its outputs;
 * vtkPenumbraMeshUpdate, vtkPenumbraMotionVolume and
 * vtkPenumbraBackprojectionIrradiance find it on their input with
 * GetFromData() and read the solution from it. The state is shared, not
 * copied: one solution per pipeline, however many filters read it.
 *
 * GetLastUpdate*() describe the last Advance() that changed the solution:
 * a full build (not incremental, with the reason) or the UpdateReport of
 * ShadowSolution::update() (incremental, or not with its reason).
 *
 * From Python: the counters and the last update's description, and
 * Irradiance() for exact values at points.
 *
 * @sa
 * vtkPenumbraSurfaceIndex vtkPenumbraMeshUpdate vtkPenumbraSceneHandle
 */

#ifndef vtkPenumbraShadowState_h
#define vtkPenumbraShadowState_h

#include "penumbraFiltersModule.h" // For export macro
#include "vtkObject.h"

#ifndef __VTK_WRAP__
#include <functional> // For the progress callback
#include <memory> // For std::unique_ptr
#include <string> // For the last update's reason
namespace penumbra
{
struct MesherOptions;
struct RefinedLighting;
struct RefinementOptions;
class ShadowSolution;
struct Scene;
struct UpdateReport;
}
#endif

class vtkDataObject;
class vtkInformationObjectBaseKey;
class vtkPenumbraSceneHandle;

class PENUMBRAFILTERS_EXPORT vtkPenumbraShadowState : public vtkObject
{
public:
  static vtkPenumbraShadowState* New();
  vtkTypeMacro(vtkPenumbraShadowState, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The key under which a state sits in a data object's information.
   */
  static vtkInformationObjectBaseKey* SHADOW_STATE();

  /**
   * The state attached to `data`, nullptr when there is none (or no data).
   */
  static vtkPenumbraShadowState* GetFromData(vtkDataObject* data);

  /**
   * Attaches `state` to `data` under SHADOW_STATE() (nullptr removes it).
   */
  static void AttachToData(vtkDataObject* data, vtkPenumbraShadowState* state);

  /**
   * What an Advance() did.
   */
  enum AdvanceKind
  {
    NOTHING = 0,     ///< already at the requested frame
    FULL = 1,        ///< built from scratch
    UPDATED = 2      ///< ShadowSolution::update() (see GetLastUpdateIncremental())
  };

  ///@{
  /**
   * Voxels per axis of the regular grid (paper §3.1). Default is 15 15 15.
   * A change takes effect at the next Advance(), which then builds from
   * scratch.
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
   * A change rebuilds the solution from scratch.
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
   * Whether a solution is held.
   */
  bool HasSolution() const;

  /**
   * The frame of the held solution; -1 without one.
   */
  int GetFrame() const;

  ///@{
  /**
   * How many full builds and update() calls the state has made.
   */
  vtkGetMacro(NumberOfFullBuilds, int);
  vtkGetMacro(NumberOfUpdates, int);
  ///@}

  /**
   * What the last Advance() did (AdvanceKind).
   */
  vtkGetMacro(LastAdvance, int);

  ///@{
  /**
   * The last change of the solution: whether it went the incremental way,
   * why not when it did not, and its wall time (seconds, mesh and
   * backprojections).
   */
  bool GetLastUpdateIncremental() const;
  const char* GetLastUpdateReason() const;
  double GetLastUpdateSeconds() const;
  ///@}

  /**
   * Exact irradiance (W/m^2, all lights) at (x, y, z) on the front of scene
   * polygon `polygonId` at the held frame (ShadowSolution::irradiance). NaN
   * without a solution or for an unknown polygon.
   */
  double Irradiance(double x, double y, double z, int polygonId) const;

#ifndef __VTK_WRAP__
  /**
   * Brings the solution to the scene and frame of `scene` (see the class
   * description). Throws what the algorithms throw; the state is then
   * empty. `progress`, when given, hears the fraction done of a full
   * build (MesherOptions::progress) and stops it by returning false
   * (penumbra::OperationCancelled is then thrown).
   */
  AdvanceKind Advance(const vtkPenumbraSceneHandle& scene, std::function<bool(double)> progress = {});

  /**
   * Drops the solution (the next Advance() builds from scratch).
   */
  void Reset();

  /**
   * The held solution, nullptr without one (C++ only).
   */
  const penumbra::ShadowSolution* GetSolution() const;

  /**
   * The report of the last change (C++ only): for a full build a
   * non-incremental report with its reason and secondsTotal; else the copy
   * of ShadowSolution::lastUpdate().
   */
  const penumbra::UpdateReport& GetLastReport() const;

  /**
   * The held solution's faces triangulated, lit and refined to
   * options.tolerance (C++ only), kept per tolerance: after an incremental
   * update only the polygons it changed are lit again (LightingCache; the
   * tolerance is relative to the first lit frame's maximum). Throws
   * std::logic_error without a solution.
   */
  const penumbra::RefinedLighting& Lighting(const penumbra::RefinementOptions& options);

  /**
   * How many polygons the last Lighting() at this tolerance looked at again,
   * and how many faces it lit again.
   */
  int GetLastLightingRelit(double tolerance) const;
  int GetLastLightingFacesRelit(double tolerance) const;

  /**
   * The mesher's options from the settings above (grid, scene analysis,
   * subsets, preview, kept structures); throws std::invalid_argument for a
   * subset that is not a list of indices.
   */
  penumbra::MesherOptions RequestedOptions() const;
#endif

protected:
  vtkPenumbraShadowState();
  ~vtkPenumbraShadowState() override;

  int GridResolution[3];
  bool SceneAnalysis = true;
  bool BoundariesOnly = false;
  bool KeepIncrementalStructures = false;
  bool IncrementalUpdates = true;
  bool SeedBackprojections = false;
  char* LightSubset = nullptr;
  char* ReceiverSubset = nullptr;
  int NumberOfFullBuilds = 0;
  int NumberOfUpdates = 0;
  int LastAdvance = NOTHING;

private:
  vtkPenumbraShadowState(const vtkPenumbraShadowState&) = delete;
  void operator=(const vtkPenumbraShadowState&) = delete;

#ifndef __VTK_WRAP__
  struct Internals;
  std::unique_ptr<Internals> Internal;
#endif
};

#endif
