#pragma once
// Casting an EV surface (paper §3.3, §4.4): every EV surface is a pencil of
// critical lines in one plane, through an apex O and the points X(t) of a
// parameter segment (t ∈ [0, 1]):
//   EV, vertex on the light:  O = light vertex, X(t) on the occluder edge;
//   EV, edge on the light:    O = occluder vertex, X(t) on the light edge;
//   non-emitter EV:           O = occluder vertex, X(t) on the other occluder
//                             edge, and the line must also meet the light.
// The occluder triangles the grid offers are cut by the plane (the
// intersection list), and a sweep over t in the plane keeps, for each line,
// the first receiver beyond the last generator when the line reaches the light
// unblocked. Every decision is an exact predicate on Epeck numbers.

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"
#include "scene/HidingRule.h"

namespace penumbra {

/// A triangle of a scene polygon, in the polygon's winding (front side =
/// positive orientation), from the polygon's double coordinates.
struct ExactTriangle {
  int polygonId = -1;
  int index = -1;  ///< within the polygon's triangulation
  ExactPoint3 a, b, c;
  Vec3 da, db, dc;  ///< the same corners as the input doubles (a, b, c are these exactly): culling, shared cut points
  /// The polygon's plane in doubles (its normal and first vertex), one for
  /// all its triangles: rounded hits on the polygon do not depend on which
  /// triangle a line met.
  Vec3 planeNormal, planePoint;
  /// For each edge (ab, bc, ca) that is a diagonal of the polygon's
  /// triangulation, the far corner of the polygon's triangle on its other
  /// side; none on the polygon's boundary. A plane holding a diagonal cuts
  /// the polygon along it when the two corners lie on either side of it.
  std::array<std::optional<ExactPoint3>, 3> across{};
};

struct Pencil {
  ExactPoint3 apex;
  ExactPoint3 from, to;  ///< the parameter segment X(t) = from + t (to − from)
  enum class Light {
    AtApex,       ///< EV with the vertex on the light
    AtParameter,  ///< EV with the edge on the light
    Crossing,     ///< non-emitter EV: the line meets the light polygon
  } light = Light::AtApex;
  /// For Light::Crossing: the light polygon (exact, convex) the lines must meet.
  std::vector<ExactPoint3> lightPolygon;
  /// A convex occluder face lying in the pencil's plane, crossed by every
  /// line (the lines graze it edge-on: EEE with two edges of one face, which
  /// degenerates to a pencil through where the third line pierces the
  /// face's plane). Its chord replaces the generator point X(t): hits on the
  /// closed chord are the face's own neighbours touching the line.
  std::vector<ExactPoint3> inPlaneFace;
  /// Beyond this distance (metres) from the generators nothing lies: where a
  /// line meets nothing its frontier ends there. 0: such lines make the
  /// frontier unknown (every cut may matter).
  double reach = 0.0;
};

/// The part of the pencil's plane where a change can alter its visibility:
/// along every line, from its light point to the first thing it meets
/// beyond the light (a blocker before the generators, or the receiver after
/// them), or to `reach` when it meets nothing. A triangle whose cut stays out
/// of it, before and after a motion, changes nothing: the incremental
/// update's test for re-sweeping a static surface (paper §4.2). Covered by
/// triangles in the pencil's chart, kept in doubles: the test only chooses
/// what to re-sweep, so it may say yes where the exact answer is no (a
/// margin far above rounding), never the reverse; exact corners would keep
/// every construction that made them alive (most of a large scene's memory).
struct PencilFrontier {
  using Corner = std::array<double, 2>;
  std::vector<std::array<Corner, 3>> triangles;
  bool everywhere = false;  ///< not known (in-plane faces, or lines with no end and no reach)
  /// EEE families: where sampled lines that land on no lit front end, with
  /// their runs (EeeLineEnds::darkEnds).
  std::vector<std::pair<int, Vec3>> darkEnds;
  /// How far from the apex (metres) the triangles reach: beyond the
  /// generator triangle (the lines' points past the parameter segment) and
  /// behind the apex. Blockers covering the pencil's lines that far decide
  /// its pieces as all of the scene's would (a truncated cast's test).
  double beyondReach = 0.0, behindReach = 0.0;
  /// Some line met nothing past its light point: its cell runs to a point
  /// `reach` far, and a truncated cast's lines are longer than its blockers.
  bool endless = false;
};

struct PencilCastResult {
  std::vector<SurfaceIntersection> intersections;
  std::vector<ReceiverPiece> pieces;
  PencilFrontier frontier;
};

/// Whether any of `cuts` (intersections in the pencil's chart, as
/// intersectPencil gives them) may enter the frontier (closed): true where
/// one does, and where one passes within 1e-9 of the coordinates' size.
bool cutsMeetFrontier(const PencilFrontier& frontier, const std::vector<SurfaceIntersection>& cuts);

/// The segment in which a plane cuts a triangle of a polygon, when the
/// polygon crosses the plane there: the triangle has corners strictly on
/// both sides, or the plane holds a diagonal of the polygon's triangulation
/// with the triangles on its two sides on the plane's two sides (then the
/// triangle whose far corner is on the positive side reports the diagonal).
/// A triangle that only touches the plane gives nothing.
std::optional<std::pair<ExactPoint3, ExactPoint3>> cutTriangle(const ExactTriangle& triangle, const ExactAffine& plane);

/// Casts the pencil against `blockers`. A receiver piece is reported only on a
/// triangle whose front faces the line's light point; a line reaches past
/// the first polygon it meets only to polygons that one is `exempt` from
/// hiding (reachedHits). Without `frontierTriangles` the frontier holds only
/// its reaches (what a truncated cast checks; the triangles are for updates).
PencilCastResult castPencil(const Pencil& pencil, const std::vector<const ExactTriangle*>& blockers,
                            const HidingExemption& exempt = {}, bool frontierTriangles = true);

/// The intersection list alone: the cuts of `triangles` by the pencil's plane
/// that reach into the cone of its lines (others cannot block or receive
/// one); what an update adds for a moved object before re-sweeping. The
/// lists castPencil stores are made the same way.
std::vector<SurfaceIntersection> intersectPencil(const Pencil& pencil,
                                                 const std::vector<const ExactTriangle*>& triangles);

/// Re-runs the 2D visibility sweep from a stored intersection list (the
/// incremental update's cheap path, paper §4.4): the listed triangles are
/// cut again and swept, no other blocker looked at.
PencilCastResult sweepPencil(const Pencil& pencil, const std::vector<IntersectedTriangle>& intersections,
                             const std::function<const ExactTriangle&(int polygonId, int triangle)>& triangleOf,
                             const HidingExemption& exempt = {});

}  // namespace penumbra
