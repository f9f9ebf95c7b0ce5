#pragma once
// Casting an EEE surface (paper §2.2, §4.3): the lines meeting three edges
// form a ruled quadric; for a point ℓ(t) of the parameter edge L the line is
// plane(ℓ, E1) ∩ plane(ℓ, E2). With L on the light (type 4) the lines start
// at ℓ(t); with L a third occluder edge (type 5) they start where they cross
// the light's plane, and count only where that point lies on the light.
// It meets a receiver in a conic, inserted as a polyline whose vertices lie
// exactly on the conic (exact line at a rational t, exact intersection).
// Visibility along each line is decided exactly at the sampled t; where it
// changes between samples (at an irrational t in general, an EEEE line), the
// polyline stops at the last sample on its side, within the chord tolerance.

#include <functional>
#include <utility>
#include <vector>

#include "events/DiscontinuitySurface.h"
#include "events/PencilCasting.h"
#include "geometry/PlaneChart.h"
#include "scene/HidingRule.h"

namespace penumbra {

struct EeeFamily {
  ExactPoint3 lightFrom, lightTo;  ///< the parameter edge: a light edge (or the part in use), or occluder edge E0
  ExactPoint3 a1, b1;              ///< occluder edge E1
  ExactPoint3 a2, b2;              ///< occluder edge E2
  /// Type 5 (three occluder edges): the light polygon (exact, convex) the
  /// lines must cross. Empty: the parameter edge lies on the light (type 4).
  std::vector<ExactPoint3> lightPolygon;
};

/// The critical line at ℓ(t), oriented away from the light (into its
/// emitting side), and where it crosses E1 and E2.
struct EeeLine {
  ExactPoint3 origin;  ///< on the light's plane: ℓ(t) on the light edge, or where the line crosses it (type 5)
  ExactKernel::Vector_3 direction;
  ExactFT s1, s2;      ///< origin + s·direction meets E1, E2
  ExactFT u1, u2;      ///< the crossing's parameter along E1, E2 (in [0, 1] when it meets them)
  ExactFT s0 = 0;      ///< type 5: origin + s0·direction = ℓ(t) on E0
  bool onLight = true; ///< type 5: the origin lies on the (closed) light polygon
  bool throughE0 = false;  ///< type 5: E0 is a generator (s0 counts)
};

/// The line at t, or nothing where it is undefined (the two planes
/// coincide, or the line lies in the light's plane).
std::optional<EeeLine> eeeLineAt(const EeeFamily& family, const ExactAffine& lightPlane, const ExactFT& t);

/// Whether the line at t meets both segments (and E0 and the light, type 5), beyond the light.
bool eeeLineValid(const EeeLine& line);

/// Whether the family's lines all lie in one plane: when two of its three
/// lines are coplanar (parallel or meeting; under axis-aligned occluders a
/// light edge is parallel to many occluder edges). The lines meeting two
/// coplanar lines and a third lie in their plane (through where the third
/// crosses it) or pass through their meeting point; both ways, every line of
/// a family parameterised along one of the three that meets the other two
/// lies in one plane, and so does its trace on a receiver: castEee's pieces
/// that meet end to end on one receiver triangle are collinear. Otherwise
/// the three are pairwise skew and rule a quadric: a curved trace.
bool eeeFamilyIsPlanar(const EeeFamily& family);

/// The chord error of EEE polylines, as a fraction of the scene's size
/// (what DiscontinuityMesher casts with): below it, mesh features are
/// within the curves' approximation.
constexpr double kEeeChordTolerance = 1e-6;

struct EeeCastOptions {
  double chordTolerance = 1e-6;  ///< metres: chord error of the polyline and bisection stop
  int initialSamples = 16;       ///< per interval, before adaptive refinement
  int maxDepth = 24;
  /// Where every object lies at every pose (the grid's bounds): a line
  /// leaving it meets nothing more. Empty: not known.
  Box3 bounds;
  /// Per PolygonId, whether its plane passes within kNearLight of the light
  /// on its front (DiscontinuityMesher's LightFrame::polygonNearLight). With
  /// it, bounds, and no such polygon among the blockers, a sampled line
  /// stops testing triangles wholly beyond its first receiver (past it a
  /// line reaches only polygons within 1e-6 of its length: HidingRule).
  /// Null: every triangle along every line is tested.
  const std::vector<bool>* nearLight = nullptr;
  /// Interior vertices of curved traces (samples at double parameters
  /// inside an interval, on receivers where the trace is a proper conic) as
  /// doubles computed from the generators' doubles instead of exact
  /// constructions: a chord end moved by rounding, well inside the chord
  /// tolerance, without the construction's DAG kept with every mesh vertex.
  /// Straight traces and interval ends stay exact (they meet other events).
  bool roundCurvedVertices = false;
};

/// Where castEee's sampled lines end when not on a lit front. Every sampled
/// line runs from the light edge past the generators to a piece's vertex, to
/// one of these ends, or (unbounded) on: what a motion must meet to change
/// any sample, and so the pieces (the bisections follow the samples).
struct EeeLineEnds {
  /// Some line reached past the generators unblocked, met nothing and its
  /// end is not known (no bounds, or its origin outside them).
  bool unbounded = false;
  /// (run, point) for each sampled line whose first polygon past the
  /// generators faces away from it (the hit), or that meets nothing before
  /// it leaves EeeCastOptions::bounds (where it leaves); in doubles.
  std::vector<std::pair<int, Vec3>> darkEnds;
};

/// Casts the family over the given t-intervals (where both edges are outline
/// edges seen along the line and the line meets both segments).
/// Whether an interval of t is too narrow for samples at doubles (the edges
/// nearly parallel): then its samples and bisections are fractions of the
/// way along it (eeeFractionOf), exact.
bool eeeNarrowInterval(const std::pair<ExactFT, ExactFT>& interval);
ExactFT eeeFractionOf(const std::pair<ExactFT, ExactFT>& interval, double fraction);

/// The parameters of castEee's initial samples on one interval, its ends
/// included. A run is the stretch between two consecutive ones; castEee's
/// pieces of a run depend only on the lines of that run.
std::vector<ExactFT> eeeSampleParameters(const std::pair<ExactFT, ExactFT>& interval, const EeeCastOptions& options);

/// Which runs to cast (numbered over all intervals in order); empty: all.
using EeeRunSelection = std::function<bool(int run)>;

/// Which sampled lines are events (e.g. every generator an outline edge seen
/// along the line, where that can change at irrational t); empty: all.
using EeeLineFilter = std::function<bool(const EeeLine&)>;

std::vector<ReceiverPiece> castEee(const EeeFamily& family, const ExactAffine& lightPlane,
                                   const std::vector<std::pair<ExactFT, ExactFT>>& intervals,
                                   const std::vector<const ExactTriangle*>& blockers,
                                   const EeeCastOptions& options, EeeLineEnds* lineEnds = nullptr,
                                   const EeeLineFilter& isEvent = {}, const EeeRunSelection& castRun = {},
                                   std::vector<int>* pieceRuns = nullptr, const HidingExemption& exempt = {});
// lineEnds, when given, says where sampled lines that reach past the
// generators unblocked without landing on a lit front end (those lines' ends
// are not among the pieces). pieceRuns, when
// given, receives the run of every piece. A line reaches past the first
// polygon it meets only to polygons that one is `exempt` from hiding
// (reachedHits), each receiving the event.

}  // namespace penumbra
