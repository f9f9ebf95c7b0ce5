#pragma once
// Lambert's closed form for the irradiance from a uniform Lambertian polygon.

#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

/// (1/2) Σ β_i n·unit(R_i × R_{i+1}) over the closed loop, R_i = v_i − x.
/// Multiply by the radiance to get irradiance. The sign follows the winding:
/// a loop turning counter-clockwise about `normal` (right-hand rule) gives a
/// positive factor, so holes wound the other way subtract. The loop must lie
/// in front of x (clip to the horizon first). atan2, not acos: acos of a
/// normalised dot loses ~ε/sinβ on short edges.
double lambertLoopFactor(const Vec3& x, const Vec3& normal, const std::vector<Vec3>& loop);

/// Unoccluded irradiance factor of a planar polygon (clipped to x's horizon
/// here), for any orientation of the loop.
double unoccludedPolygonFactor(const Vec3& x, const Vec3& normal, const std::vector<Vec3>& polygon);

}  // namespace penumbra
