#pragma once
// The motion volume of paper §3.2 for one light: every line from the light
// through a moving object (its bounding box) lies inside the convex hull of
// the light, the box and the box's far shadow (its corners pushed away from
// every light vertex beyond the scene). The paper bounds the same region by
// planes: those of the maximal EV surfaces, planes parallel to the light,
// the out-plane and the four planes from the boxes; the hull is that region
// computed directly (CGAL's convex_hull_3 with exact predicates).

#include <vector>

#include "geometry/Vec3.h"
#include "meshing/UpdateReport.h"

namespace penumbra {

/// The volume swept by lines from the light polygon through any of `boxes`
/// (all in one hull), reaching `reach` beyond them. `margin` widens the
/// boxes (metres) so that the volume is conservative.
MotionVolume buildMotionVolume(int lightId, const std::vector<Vec3>& lightPolygon, const std::vector<Box3>& boxes,
                               double reach, double margin);

/// The convex hull of points as a volume (lightId -1): e.g. the region an
/// EEE surface's lines can be changed in. Each point is widened by 1e-6 of
/// the set's extent along the axes (so flat sets give a thin solid with
/// well-computed planes); no points, or a non-finite one, give a volume
/// without half-spaces, which holds everything.
MotionVolume convexHullVolume(const std::vector<Vec3>& points);

/// Whether the convex hull of `points` may come within `margin` of an
/// axis-aligned box, without building the hull: false only with a
/// certificate, a direction along which every point lies more than `margin`
/// (plus the hair convexHullVolume widens points by, plus rounding) beyond
/// the box. The direction comes from Frank–Wolfe steps towards the point of
/// hull − box nearest the origin; true as soon as they reach a point of the
/// hull that near the box. Where a few dozen steps decide neither, the hull
/// is built (convexHullVolume, mayIntersect): the answer is then that of the
/// hull, and never false where the hull meets the box. No points, or a
/// non-finite one: true.
bool hullMayMeetBox(const std::vector<Vec3>& points, const Box3& box, double margin);

/// Whether an axis-aligned box may meet the volume (false only when the box
/// lies wholly outside one of its half-spaces).
bool mayIntersect(const MotionVolume& volume, const Box3& box, double margin);

}  // namespace penumbra
