#pragma once
// Irradiance from a backprojection (Drettakis & Fiume 1994): inside one face
// of a complete discontinuity mesh the labelled visible region of a light
// keeps its structure, so at any point x of the closed face each region
// vertex is rebuilt from its generators as seen from x, and Lambert's formula
// is integrated over the rebuilt loops. At a vertex of the face this is the
// limit from inside the face, which is what a mesh vertex needs on either
// side of a contact (D0) edge.
//
// Constructions in double, from the generators each time (never
// accumulated): a vertex is the intersection of at most three planes through
// input points, exact to a few ulps unless those planes are nearly parallel.

#include <optional>

#include "irradiance/ReferenceIrradiance.h"
#include "scene/Scene.h"

namespace penumbra {

/// The visible region `aspect` (labelled, from a point of the same face)
/// rebuilt at x on a receiver with unit normal `normal`.
std::vector<std::vector<Vec3>> rebuildAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                             const Vec3& normal);

/// Irradiance of `light` at x from the rebuilt aspect, W·m⁻².
double evaluateAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x, const Vec3& normal);

/// The same, or nothing when the rebuilt region is not a valid instance of
/// the aspect at x: a vertex could not be built (x on a generator's line, as
/// at the corner of a contact), a loop turned over or crosses itself. That
/// happens only where x is outside the aspect's face (an incomplete mesh) or
/// at a singular point of it, and the caller must then use another path.
/// `where`: Closure for a point of the face's boundary (a mesh vertex),
/// where the loop may fold over itself by rounding (see FoldSlack in the
/// source); Interior (the default) allows no fold.
enum class AspectPoint { Interior, Closure };
std::optional<double> evaluateAspectChecked(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                            const Vec3& normal, AspectPoint where = AspectPoint::Interior);

/// The aspect taken to another point x of its face: loops rebuilt at x,
/// irradiance at x, the same labels and occluders; or nothing where it does
/// not rebuild validly there (as evaluateAspectChecked, and every vertex on
/// or inside the light's outline) or x is behind the light. What a face gets from a neighbour across edges that carry no event
/// of this light.
std::optional<VisibleRegion> moveAspect(const VisibleRegion& aspect, const Light& light, const Vec3& x,
                                        const Vec3& normal);

}  // namespace penumbra
