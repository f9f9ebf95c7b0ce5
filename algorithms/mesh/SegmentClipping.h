#pragma once
// Exact clipping of a segment to a closed simple polygon (convex or not), so
// that events reaching slightly past a receiver, or running along its
// outline, enter its mesh only where they lie on the receiver.

#include <vector>

#include "geometry/Kernel.h"

namespace penumbra {

/// The maximal pieces of segment [a, b] inside or on the closed polygon
/// `outline` (simple, either orientation), ordered from a to b. A degenerate
/// input or an intersection that is only a point gives no piece; every
/// piece has positive length and its endpoints are exact intersection points.
std::vector<ExactSegment2> clipSegmentToPolygon(const ExactPoint2& a, const ExactPoint2& b,
                                                const std::vector<ExactPoint2>& outline);

}  // namespace penumbra
