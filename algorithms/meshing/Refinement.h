#pragma once
// Refinement of the lit mesh for rendering (Drettakis & Fiume 1996): inside
// a face of the complete discontinuity mesh irradiance is smooth, so the
// face's triangles are split until linear interpolation of their exact
// corner values reproduces the exact irradiance to a tolerance. Every added
// vertex gets its exact value from the face's backprojection, like the
// corners of the constrained triangulation.
//
// The test of a triangle: the exact irradiance at its centroid and at its
// edge midpoints against the linear interpolation of its corners. A failing
// triangle gets its centroid and the midpoints of its failing edges as
// Steiner points, and the face is re-triangulated (triangulateFace). A
// midpoint on a face boundary edge goes into both faces sharing that mesh
// edge, so the triangulations of neighbouring faces stay conforming (no
// T-junction); points are never put on a boundary edge of one face alone.

#include <vector>
#include <functional>
#include <memory>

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
  int maxRounds = 8;
  int maxExtraPointsPerFace = 2000;
  /// Split face boundary edges (in both faces sharing them) where their
  /// midpoint fails. Off: Steiner points strictly inside faces only, and
  /// boundary edges keep whatever error they have.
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
  long long steinerPoints = 0;     ///< added vertices (a split boundary edge counts once per face)
  long long boundarySplits = 0;    ///< boundary-edge midpoints among them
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

/// Lit, refined triangles kept per polygon across the frames of an updated
/// ShadowSolution: only the polygons whose faces or backprojections changed
/// (UpdateReport::relitReceivers) are triangulated, lit and refined again
/// (all of them when the options change). The tolerance is relative to the
/// first frame's maximum (options.referenceMaximum, unless given), so the
/// result equals refineLighting with that reference.
class LightingCache {
 public:
  /// `changed`: PolygonIds to redo; null: every polygon.
  RefinedLighting update(const ShadowSolution& solution, const RefinementOptions& options,
                         const std::vector<int>* changed);
  /// How many polygons the last update lit again.
  int lastRelit() const { return lastRelit_; }
  /// The irradiance the tolerance is relative to (0 before the first update).
  double referenceMaximum() const { return reference_; }

 private:
  struct PolygonLighting {
    std::vector<LitTriangle> triangles;  ///< face ids from 0 within the polygon
    double maximum = 0.0;
    RefinementStats stats;
  };
  std::vector<PolygonLighting> polygons_;
  RefinementOptions options_;
  double reference_ = 0.0;
  int lastRelit_ = 0;
};

}  // namespace penumbra
