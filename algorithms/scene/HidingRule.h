#pragma once
// Which polygon can hide which: one rule for the reference clipping and for
// the event casts, so the mesh has an edge wherever the reference's value
// changes.

#include <functional>

#include "scene/Scene.h"

namespace penumbra {

/// The slack of the rule, relative to the scene size: rounding's scale for
/// points built from the contract's double coordinates.
constexpr double kHidingSlack = 1e-12;

/// Whether `occluder` lies wholly on or behind the plane of `receiver`, to
/// within kHidingSlack of the scene size: it then hides no point of the
/// receiver from any light. A segment from a receiver point to a light runs
/// in front of that plane, so only rounding could make such a polygon cut
/// it: a neighbour across a convex edge, or a copy of the receiver moved by
/// a rounding error (two boxes of one geometry), which gathers the same
/// light as the receiver and hides none of it. Doubles, deterministic: every
/// caller gets the same answer for the same pair.
bool hidesNothingOf(const ScenePolygon& occluder, const ScenePolygon& receiver, double sceneSize);

/// hidesNothingOf by polygon id (occluder, receiver), for code that knows
/// only ids; empty where no exemption applies.
using HidingExemption = std::function<bool(int occluderId, int receiverId)>;

/// The exemption of a frame (which must outlive it).
HidingExemption hidingExemptionOf(const FrameGeometry& frame, double sceneSize);

}  // namespace penumbra
