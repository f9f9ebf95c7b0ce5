#pragma once
// Drettakis & Fiume's structural update of a backprojection across one
// visual event (1994, §4): a face's labelled visible region of a light made
// from its neighbour's by the change the event on the edge between them
// names, with nothing clipped.
//
// Every EV and EEE event is a point feature p of the visible region's
// boundary (a light vertex, the image of an occluder vertex, a crossing of
// two occluder edges' images) passing over a line L (the image of an
// occluder edge, or a light edge). Near that point the light plane holds at
// most three lines: the two through p and L. What is visible there follows
// from which side of each line is blocked (outside the light, or the
// occluder's side), and the event only changes the boundary inside a small
// disc around the meeting point: the pieces of those three lines that bound
// the visible region, before (p on one side of L) and after (on the other).
// So the edit works on that local picture: it finds the local boundary of
// the before-picture in the neighbour's loops (the check that the event is
// the one the neighbour's aspect sees; nothing is edited otherwise), cuts it
// out, and joins the loose ends through the after-picture's boundary by the
// lines they leave the disc along. Loops may split, merge, appear or vanish.
//
// Topology comes from the labels and the event's generators; the sides and
// directions of the three lines from the geometry at the face's point, in
// doubles, refused where they are nearly degenerate. The result must
// rebuild validly at the face's point (moveAspect's check) or nothing is
// returned. Sound where the mesh is complete, like carrying an aspect across
// an edge without events; the tests compare every face with the whole
// clipping.

#include <map>
#include <optional>
#include <vector>
#include <string>

#include "events/DiscontinuitySurface.h"
#include "irradiance/ReferenceIrradiance.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

/// Why an edit was not made (counted by the caller; the face is then clipped).
enum class AspectEditRefusal {
  None,
  EventKind,      ///< contacts, horizon and face-plane events, light cuts: not local edits
  Degenerate,     ///< nearly parallel lines, a silhouette not of two edges at a vertex, ...
  NotSeparating,  ///< p on the same side of L seen from both faces
  NoMatch,        ///< the neighbour's aspect does not hold the event's before-picture
  Occupied,       ///< something else lies in the triangle the event changes (an event the edge lacks)
  Invalid,        ///< the edited aspect does not rebuild validly at the face's point
};

/// A short snake_case name (stats.json, benchmark counters).
const char* refusalName(AspectEditRefusal refusal);

struct AspectEditResult {
  std::optional<VisibleRegion> aspect;
  AspectEditRefusal refusal = AspectEditRefusal::None;
  bool strip = false;  ///< edited by the strip picture (editAspectAcrossEvents)
  /// A strip edited from the face's picture alone: seen from the neighbour's
  /// point, the occluder edge's image lies wholly outside the light.
  bool oneSided = false;
};

/// What the edits of one frame share: the frame, its topology, which objects
/// have a vertex at each position (labels name features by position), the
/// scene's size, and the margin the doubles of the checks against the scene
/// are allowed (1e-9 of that size).
struct AspectEditContext {
  AspectEditContext(const FrameGeometry& frame, const SceneTopology& topology, double sceneSize);
  const FrameGeometry& frame;
  const SceneTopology& topology;
  double sceneSize;
  double margin;
  std::map<Vec3, std::vector<int>> objectsAt;
};

/// The aspect of a face at its point `x` (on polygon `receiver`) from
/// the neighbour's `from` (vertices as seen from `fromPoint`), across `event`,
/// a surface of light `light`.
AspectEditResult editAspectAcrossEvent(const VisibleRegion& from, const Vec3& fromPoint,
                                       const DiscontinuitySurface& event, const Light& light,
                                       const AspectEditContext& context, const Vec3& x, const ScenePolygon& receiver);

/// The same across every surface of light `light` the edge between the
/// faces holds. One surface: the edit above. Several (or one whose point
/// picture is degenerate): they must be one *strip* event, an occluder edge
/// parallel to a light edge, whose common plane holds the EV surfaces of
/// both edges' ends; crossing it moves the edge's image across the light
/// edge's line, and the strip between them along their common stretch is
/// what changes (the local picture: the two lines and the lines through
/// the stretch's end features). Anything else is refused (EventKind).
AspectEditResult editAspectAcrossEvents(const VisibleRegion& from, const Vec3& fromPoint,
                                        const std::vector<const DiscontinuitySurface*>& events, const Light& light,
                                        const AspectEditContext& context, const Vec3& x, const ScenePolygon& receiver);

}  // namespace penumbra
