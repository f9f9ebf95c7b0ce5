#pragma once
// The app's one VTK pipeline, and nothing else (no Qt here):
//
//   vtkPenumbraSceneSource -> vtkPenumbraSurfaceIndex -> vtkPenumbraMeshUpdate
//        -> vtkPenumbraBackprojectionIrradiance, and vtkPenumbraMotionVolume
//
// compute() brings the pipeline to a file and a frame and returns copies of
// every output the views draw (so the GUI thread can render them while the
// next frame is computed in the worker). A frame change of the same file
// goes through the filters' incremental path (ShadowSolution::update).
//
// Threading: compute() runs in one worker thread at a time; requestAbort()
// may be called from any thread; the solution accessors are for the GUI
// thread while no compute() runs (the caller guarantees it).

#include <vtkSmartPointer.h>

#include <array>
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkPenumbraShadowState;
class vtkPenumbraSceneHandle;

namespace penumbra::gui {

/// A dynamic object moved off its pose (vtkPenumbraSceneSource::SetObjectOffset):
/// translate x, y, z (m), rotation about z (degrees), uniform scale.
struct ObjectOffset {
  std::array<double, 3> translate{0.0, 0.0, 0.0};
  double rotateZDegrees = 0.0;
  double scale = 1.0;
  bool isIdentity() const {
    return translate == std::array<double, 3>{0.0, 0.0, 0.0} && rotateZDegrees == 0.0 && scale == 1.0;
  }
};
/// Object index -> its offset.
using ObjectOffsets = std::map<int, ObjectOffset>;

/// Everything one computed frame shows, copied out of the pipeline.
struct FrameResult {
  bool ok = false;
  bool cancelled = false;
  std::string error;  ///< when !ok and !cancelled

  std::string fileName;
  int frame = 0;
  int frameCount = 0;
  int polygonCount = 0;
  int lightCount = 0;
  /// The scene's dynamic objects: index (ObjectId) and name.
  std::vector<std::pair<int, std::string>> dynamicObjects;
  /// The offsets this frame was computed with (empty: the file's poses).
  ObjectOffsets offsets;

  vtkSmartPointer<vtkPolyData> polygons;         ///< scene polygons (PolygonId, ObjectId, Dynamic)
  vtkSmartPointer<vtkPolyData> lights;           ///< light polygons (LightId, Radiance)
  vtkSmartPointer<vtkPolyData> litMesh;          ///< refined, exact Irradiance (+ Illuminance)
  vtkSmartPointer<vtkPolyData> edges;            ///< mesh edges (EventType, LightId, PolygonId)
  vtkSmartPointer<vtkPolyData> modifiedRegions;  ///< R2d of the last update
  vtkSmartPointer<vtkPolyData> surfaces;         ///< surface pieces (SurfaceId, EventType, ...)
  vtkSmartPointer<vtkPolyData> motionVolumes;    ///< LightId, Part, Volume
  vtkSmartPointer<vtkImageData> grid;            ///< voxels (PolygonCount, SurfaceCount)

  /// How the solution got to this frame.
  bool fullBuild = false;    ///< built from scratch (first frame, another file)
  bool incremental = false;  ///< ShadowSolution::update went the incremental way
  bool changed = false;      ///< false: the solution was already at this frame
  std::string reason;        ///< why not incremental
  double solutionSeconds = 0.0;  ///< mesh + backprojections (the state's last change)
  double pipelineSeconds = 0.0;  ///< wall time of the whole compute(), refinement included
  int facesModified = 0;
  int facesReevaluated = 0;
  double maximumIrradiance = 0.0;
  bool luminance = false;  ///< values are lux (Illuminance)
  /// What the scene analysis found and the mesher skipped (read-only text, issue 9).
  std::string sceneAnalysis;
};

class ShadowPipeline {
 public:
  ShadowPipeline();
  ~ShadowPipeline();
  ShadowPipeline(const ShadowPipeline&) = delete;
  ShadowPipeline& operator=(const ShadowPipeline&) = delete;

  /// Progress of the whole compute in [0, 1] and the stage running.
  using ProgressCallback = std::function<void(double progress, const char* stage)>;

  /// Brings the pipeline to (fileName, frame), the dynamic objects moved by
  /// `offsets` on top of their poses, and copies its outputs. An offset
  /// change of the same file goes through the incremental path too.
  /// Never throws: failures come back in FrameResult::error.
  /// Asks for less (issue 9; see vtkPenumbraSurfaceIndex): comma-separated
  /// light indices and PolygonIds ("" for all), the boundaries-only preview.
  /// Takes effect at the next compute(), which then builds from scratch.
  void setMeshingRequest(const std::string& lights, const std::string& receivers, bool boundariesOnly);

  FrameResult compute(const std::string& fileName, int frame, const ObjectOffsets& offsets,
                      double refinementTolerance, bool luminance, const ProgressCallback& progress);

  /// Asks the running compute() to stop at the filters' next check (they
  /// check between their steps; one long call into algorithms/ runs to its
  /// end first). The result then says `cancelled`.
  void requestAbort();
  /// Forgets an abort request: call it before starting a compute() (not
  /// from within, so that a cancel right after the start is not lost).
  void clearAbort();

  /// The state and the scene of the last successful compute() (nullptr
  /// before). GUI thread only, while no compute() runs.
  vtkPenumbraShadowState* state() const;
  vtkPenumbraSceneHandle* sceneHandle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::gui
