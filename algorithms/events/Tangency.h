#pragma once
// Whether a critical plane is tangent to an occluder at an edge or a vertex:
// the condition for an EV surface to change what a receiver sees (a plane
// that cuts through the solid there only grazes one face into the other).
// Decided with exact orientation predicates on the polygons' own doubles.

#include <vector>

#include "geometry/Kernel.h"
#include "geometry/Vec3.h"
#include "scene/Scene.h"
#include "topology/SceneTopology.h"

namespace penumbra {

/// The plane through `eye` and topology edge `edge` leaves every face along
/// the edge on one side (a boundary edge is always tangent), and no face is
/// edge-on to the eye. Then, seen from any point of that plane, the faces
/// project to one side of the edge: it is an outline edge of their union.
/// No solid is assumed; polygons are two-sided surfaces.
bool planeTangentAtEdge(const SceneTopology& topology, const FrameGeometry& frame, int edge, const Vec3& eye);
bool planeTangentAtEdge(const SceneTopology& topology, const FrameGeometry& frame, int edge,
                        const ExactPoint3& eye);

/// Seen from `eye`, topology vertex `vertex` is a corner of the outline of
/// the faces around it: one of its edges is an outline edge (above).
bool isOutlineVertex(const SceneTopology& topology, const FrameGeometry& frame, int vertex,
                     const ExactPoint3& eye);

/// The parameters t ∈ (0, 1) where the point a + t (b − a) crosses the plane
/// of a face around `vertex` (where its outline status can change), sorted.
std::vector<ExactFT> outlineChanges(const SceneTopology& topology, const FrameGeometry& frame, int vertex,
                                    const ExactPoint3& a, const ExactPoint3& b);

}  // namespace penumbra
