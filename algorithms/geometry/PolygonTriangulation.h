#pragma once
// Ear clipping of a simple planar polygon (convex or not) with exact
// orientation predicates, so that non-convex occluders can be clipped as
// convex pieces. Zero-area ears (collinear vertices) are dropped.

#include <array>
#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

/// Triangles as vertex-index triples, in the polygon's winding.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3>& polygon,
                                                   const Vec3& normal);

}  // namespace penumbra
