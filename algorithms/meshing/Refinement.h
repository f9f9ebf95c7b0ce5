#pragma once
// Refinement of the lit mesh for rendering (Drettakis & Fiume 1996): inside
// a face of the complete discontinuity mesh irradiance is smooth, so the
// face's triangles are split until linear interpolation of their exact
// corner values reproduces the exact irradiance to a tolerance. Every added
// vertex gets its exact value from the face's backprojection, like the
// corners of the constrained triangulation.
//
// Local by construction, so that an update relights only the faces it
// changed. A mesh edge is split on its own: bisected (dyadic points along
// it) while the exact value at a piece's midpoint, seen from a face beside
// it, leaves the interpolation of the piece's ends; both faces beside the
// edge take the union of both sides' points, so neighbouring triangulations
// stay conforming (no T-junction). A face then refines its interior alone:
// the exact irradiance at each triangle's centroid and at the midpoints of
// its interior edges against the linear interpolation of its corners; a
// failing triangle gets its centroid and the midpoints of its failing
// interior edges as Steiner points, and the face is re-triangulated
// (triangulateFace). What a face gets is therefore a function of its own
// backprojection and boundary and of its neighbours' values on the edges
// they share.

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "meshing/ShadowSolution.h"

namespace penumbra {

struct RefinementOptions {
  /// Largest interpolation error allowed, relative to the frame's maximum
  /// irradiance over the vertices of the constrained triangulation (0.01 =
  /// 1 %). At most 0: no refinement, the constrained triangulation alone.
  double tolerance = 0.01;
  /// The samples must pass at this fraction of the tolerance: for a locally
  /// quadratic irradiance the error anywhere in a triangle is at most 4/3 of
  /// its worst edge-midpoint error, so passing at one half leaves a margin
  /// for the points between the samples.
  double sampleMargin = 0.5;
  /// Rounds of a face's interior refinement, and how deep a mesh edge is
  /// bisected (at most 2^maxRounds - 1 points on one edge); 0 to 20.
  int maxRounds = 8;
  /// Interior Steiner points of one face at most.
  int maxExtraPointsPerFace = 2000;
  /// Split mesh edges (in both faces sharing them) where their midpoint
  /// fails. Off: Steiner points strictly inside faces only, and mesh edges
  /// keep whatever error they have.
  bool splitFaceEdges = true;
  /// When > 0, the tolerance is relative to this irradiance (W·m⁻²) instead
  /// of the frame's maximum. A LightingCache fixes it at its first frame, so
  /// that a frame keeps the refinement of every polygon it did not change.
  double referenceMaximum = 0.0;
  /// Called per polygon with the fraction done (0 to 1); returning false
  /// stops the work with OperationCancelled (scene/SceneError.h).
  std::function<bool(double)> progress;
};

struct RefinementStats {
  double maximumIrradiance = 0.0;  ///< over the constrained triangulation's vertices
  double absoluteTolerance = 0.0;  ///< tolerance × maximum, W·m⁻²
  int rounds = 0;                  ///< rounds that added points
  long long steinerPoints = 0;     ///< added vertices (a point on a mesh edge counts once per face)
  long long boundarySplits = 0;    ///< points on mesh edges among them
  int facesRefined = 0;            ///< faces with at least one added vertex
  int facesAtCap = 0;              ///< faces that reached maxExtraPointsPerFace
  int facesOverTolerance = 0;      ///< faces with a failing sample at the end (cap or rounds)
  long long evaluations = 0;       ///< exact irradiance evaluations
  /// Triangles left unrefined because an evaluation at a corner or sample
  /// was not finite (a backprojection that cannot be rebuilt there), and
  /// output corners whose irradiance is not finite: both should be 0.
  long long nonFiniteTriangles = 0;
  long long nonFiniteVertices = 0;
  double seconds = 0.0;
};

struct RefinedLighting {
  /// Triangles of every face (as ShadowSolution::litTriangles: same frame
  /// face ids), corners counter-clockwise seen from the front of their
  /// polygon (about frame.polygons[polygonId].normal).
  std::vector<LitTriangle> triangles;
  RefinementStats stats;
};

/// The lit triangles of `solution`, refined to `options.tolerance`.
RefinedLighting refineLighting(const ShadowSolution& solution, const RefinementOptions& options = {});

/// Lit, refined triangles kept per face across the frames of an updated
/// ShadowSolution. In the polygons an update changed
/// (UpdateReport::relitReceivers) a face is lit again when its
/// backprojection was solved again (SolvedFace::serial), its boundary
/// changed, or a neighbour's points on a shared edge changed; every other
/// face keeps its triangles (everything is redone when the options change).
/// The tolerance is relative to the first frame's maximum
/// (options.referenceMaximum, unless given), so the result equals
/// refineLighting with that reference.
class LightingCache {
 public:
  /// `changed`: PolygonIds whose faces may have changed; null: light every
  /// face afresh.
  RefinedLighting update(const ShadowSolution& solution, const RefinementOptions& options,
                         const std::vector<int>* changed);
  /// How many polygons the last update looked at (those with a face lit
  /// again among them), and how many faces it lit again.
  int lastRelit() const { return lastRelit_; }
  int lastRelitFaces() const { return lastRelitFaces_; }
  /// The irradiance the tolerance is relative to (0 before the first update).
  double referenceMaximum() const { return reference_; }

  /// What lighting one face took (internal; public for the worker in Refinement.cpp).
  struct FaceCounts {
    long long steinerPoints = 0, boundarySplits = 0, evaluations = 0;
    long long nonFiniteTriangles = 0, nonFiniteVertices = 0;
    int rounds = 0;
    bool refined = false, capped = false, failing = false;
  };
  /// Points on a face's boundary segments (their index in the face's loops,
  /// zero-length ones skipped): (segment, dyadic parameter along the segment
  /// from its lexicographically smaller end), ascending.
  using EdgePoints = std::vector<std::pair<int, int>>;
  struct FaceLighting {
    int faceId = -1;
    std::uint64_t serial = 0;                        ///< of the backprojection lit
    std::vector<std::vector<ExactPoint2>> boundary;  ///< the loops lit
    EdgePoints own;   ///< this face's bisection of its edges
    EdgePoints used;  ///< the union with the neighbours': its triangulation's boundary points
    std::vector<LitTriangle> triangles;  ///< frameFaceId unset
    double maximum = 0.0;                ///< over its boundary vertices
    bool lit = false;                    ///< solved and lit (else no triangles)
    FaceCounts counts;
  };

 private:
  std::vector<std::vector<FaceLighting>> polygons_;  ///< per polygon, its faces in mesh order
  RefinementOptions options_;
  double reference_ = 0.0;
  int lastRelit_ = 0;
  int lastRelitFaces_ = 0;
};

}  // namespace penumbra
