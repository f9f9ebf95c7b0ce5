#pragma once
// Which effects a frame calls for, decided before any surface is cast (issue 9):
// per light and per receiver, whether the receiver sees the light at all, and
// whether anything can stand between them; per light and per polygon, whether
// the polygon can shadow any receiver that is asked for. The mesher skips the
// work an answer proves empty, and counts it (MesherStats::skips).
//
// Every answer is exact or errs towards doing the work:
// - Unseen: no point of the receiver sees a point of the light. Decided with
//   exact predicates: every receiver vertex on or behind the light's plane, or
//   every light vertex on or behind the receiver's plane (the chart plane the
//   mesher and the reference use) and behind the plane of each of its triangles.
// - Unoccluded: no triangle of another polygon can meet an open segment from
//   the receiver to the light. A triangle is cleared by one of: its box
//   strictly apart from the box of receiver and light; all of it on or behind
//   the light's plane; receiver and light weakly on one side of its plane (not
//   both touching it); all of it on or behind the receiver's plane (no line
//   from the light through it reaches the receiver's front beyond it, no edge
//   of it pierces that plane); its box outside the convex hull of receiver and light
//   (MotionVolumeBuilder's conservative test, widened by a margin). A triangle
//   no test clears counts as a possible blocker.
// - A polygon casts for a light when it is a possible blocker of some asked-for
//   receiver that sees the light: a line from the light through a feature of
//   the polygon that reaches a receiver beyond crosses that receiver's shaft
//   there. Otherwise every surface with a generator on it is empty and is not
//   cast. Only for frames whose objects stay put: with incremental structures
//   kept (dynamic objects, interactive editing) a receiver may later move into
//   any shaft, so every polygon casts.

#include <memory>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace penumbra {

struct MotionVolume;

/// What one light can do on the front of one receiver.
enum class ReceiverLighting : unsigned char {
  NotAsked,    ///< the receiver or the light is outside the requested subset
  Unseen,      ///< no point of the receiver sees the light: zero, no surfaces
  Unoccluded,  ///< sees it and nothing can block: the analytic value, no shadow work
  Shadowed,    ///< some polygon may block part of the light: the full work
};

const char* toString(ReceiverLighting lighting);

struct SceneAnalysisRequest {
  std::vector<int> lights;     ///< light indices to compute; empty: every light
  std::vector<int> receivers;  ///< PolygonIds to compute; empty: every polygon
  /// Skip the surfaces of polygons that shadow no asked-for receiver. Off when
  /// the receivers may still move (incremental structures kept).
  bool silentOccluders = true;
};

/// Counts for one light (what stats.json and the app show).
struct LightAnalysisCounts {
  int unseenReceivers = 0;
  int unoccludedReceivers = 0;
  int shadowedReceivers = 0;
  int polygonsBehindLight = 0;  ///< wholly on or behind the light's plane: no line of it meets them
  int castingPolygons = 0;
  int silentPolygons = 0;       ///< shadow no asked-for receiver: cast nothing
};

class SceneAnalysis {
 public:
  /// Everything asked for, nothing proven empty (what sceneAnalysis = false gives).
  SceneAnalysis() = default;
  SceneAnalysis(const Scene& scene, const FrameGeometry& frame, const SceneAnalysisRequest& request);
  /// The same analysis of `frame` after a motion from `previousFrame`,
  /// which `previous` analysed with the same request: receivers that did not
  /// move and whose box with the light no moved polygon enters or leaves
  /// keep their answer (with the silent-occluder test on, everything is
  /// analysed again).
  SceneAnalysis(const Scene& scene, const FrameGeometry& frame, const SceneAnalysisRequest& request,
                const SceneAnalysis& previous, const FrameGeometry& previousFrame);
  /// The same request with every skip off: all asked-for pairs Shadowed, every polygon casting.
  static SceneAnalysis withoutSkips(const Scene& scene, const FrameGeometry& frame,
                                    const SceneAnalysisRequest& request);

  bool lightAsked(int light) const;
  bool receiverAsked(int polygonId) const;
  /// NotAsked outside the request; Shadowed for pairs of a default-constructed analysis.
  ReceiverLighting lighting(int light, int polygonId) const;
  /// Whether some asked-for light reaches the receiver (Unoccluded or Shadowed).
  bool seenByAnyLight(int polygonId) const;
  /// Whether surfaces with a generator on this polygon can show on an asked-for receiver.
  bool casts(int light, int polygonId) const;

  int lightCount() const { return static_cast<int>(counts_.size()); }
  const LightAnalysisCounts& counts(int light) const { return counts_.at(light); }
  int receiversAsked() const;
  bool silentOccludersTested() const { return silentTested_; }
  double seconds() const { return seconds_; }
  /// A few lines for people: per light, what is skipped and why.
  std::string summary() const;

 private:
  SceneAnalysis(const Scene& scene, const FrameGeometry& frame, const SceneAnalysisRequest& request,
                const SceneAnalysis* previous, const FrameGeometry* previousFrame);

  bool analysed_ = false;  // false: a default analysis, everything Shadowed and casting
  std::vector<char> lightAsked_;
  std::vector<char> receiverAsked_;
  std::vector<std::vector<ReceiverLighting>> lighting_;  // [light][polygon]
  std::vector<std::vector<char>> casts_;                 // [light][polygon]
  std::vector<LightAnalysisCounts> counts_;
  /// [light][polygon]: the hull of receiver and light, kept for the next
  /// frame's analysis where receivers may move (no silent-occluder test).
  std::vector<std::vector<std::shared_ptr<const MotionVolume>>> shaftHulls_;
  bool silentTested_ = false;
  double seconds_ = 0.0;
};

}  // namespace penumbra
