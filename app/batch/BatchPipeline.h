#pragma once
// The filter pipeline penumbra-batch runs (the same as the app's and the
// filters' users'): scene source → surface index (grid and surfaces; holds
// the shadow state) → mesh update (incremental between frames) →
// backprojection irradiance. VTK's errors become one-line InputErrors.

#include <functional>
#include <memory>
#include <string>

class vtkPenumbraBackprojectionIrradiance;
class vtkPenumbraMeshUpdate;
class vtkPenumbraShadowState;
class vtkPolyData;

namespace penumbra::batch {

class BatchPipeline {
 public:
  /// `lights`, `receivers`: comma-separated subsets ("" for all); see vtkPenumbraSurfaceIndex.
  /// `incrementalUpdates` off: every frame will be solved from scratch, so
  /// nothing only an update reads is built (vtkPenumbraSurfaceIndex::IncrementalUpdates).
  BatchPipeline(const std::string& scenePath, int gridResolution, double tolerance, const std::string& lights = "",
                const std::string& receivers = "", bool boundariesOnly = false, bool sceneAnalysis = true,
                bool seedBackprojections = false, bool incrementalUpdates = true);
  ~BatchPipeline();

  /// The mesh and backprojections of frame k (from scratch when asked, else
  /// incrementally from the frame before); throws InputError on failure.
  void solve(int k, bool fromScratch);
  /// solve(), then the lit refined mesh of that frame.
  void light(int k, bool fromScratch);

  /// Calls `report(stage, fraction)` on each filter's progress events (the
  /// surface index's follow the mesher's casting and insertion).
  void reportProgress(std::function<void(const std::string& stage, double fraction)> report);

  vtkPenumbraShadowState* state() const;
  /// After light(): the contract's frame_KKKK.vtp and frame_KKKK_edges.vtp contents.
  vtkPolyData* litMesh() const;
  vtkPolyData* edges() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::batch
