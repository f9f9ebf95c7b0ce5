#pragma once
// The geometric checks of contract §1 on one polygon in world coordinates.
// Each returns the reason for refusal, or nothing when the polygon is fine;
// the caller adds the file, the element and the PolygonId to the message.

#include <optional>
#include <string>
#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

/// Repeated or non-finite vertices, fewer than 3 vertices, area at most
/// 1e-12·size², a vertex beyond 1e-6·size of the plane.
std::optional<std::string> planarPolygonFault(const std::vector<Vec3>& polygon, double sceneSize);

/// An occluder/receiver polygon: planarPolygonFault, then simplicity decided
/// with exact predicates (edges that cross or touch, adjacent edges folding
/// back onto each other).
std::optional<std::string> scenePolygonFault(const std::vector<Vec3>& polygon, double sceneSize);

/// A light: planarPolygonFault, then strict convexity (no reflex and no
/// collinear consecutive vertices, winding once), with exact predicates.
std::optional<std::string> lightPolygonFault(const std::vector<Vec3>& polygon, double sceneSize);

/// The contract's tolerances, relative to the scene size.
constexpr double kPlanarityTolerance = 1e-6;
constexpr double kDegenerateAreaTolerance = 1e-12;

}  // namespace penumbra
