#pragma once
// Checks of a whole ShadowSolution shared by the meshing, incremental and
// hard-case tests: valid arrangements, finite values, mesh-vertex irradiance
// against the exact reference path, and an incremental solution against a
// full recompute of its frame (edge for edge, face for face).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "MeshEdgeKeys.h"
#include "irradiance/ReferenceIrradiance.h"
#include "meshing/MeshChecks.h"
#include "meshing/ShadowSolution.h"

namespace penumbra::test {

/// Every face's backprojections against the whole clipping at the point it
/// was solved at (meshing/MeshChecks.h), with the first few differences described.
struct Comparison {
  int aspects = 0;
  int keyDifferences = 0;
  int valueDifferences = 0;
  std::string examples;
};

inline Comparison compareWithWholeClipping(const Scene& scene, const ShadowSolution& solution) {
  const PropagationCheck check = checkAgainstWholeClipping(scene, solution);
  Comparison c{check.aspects, check.keyDifferences, check.valueDifferences, {}};
  for (const AspectDifference& d : check.differences) {
    if (c.examples.size() >= 2000) break;
    c.examples += "polygon " + std::to_string(d.polygonId) + " face " + std::to_string(d.faceId) + " light " +
                  std::to_string(d.light) + ": propagated " + std::to_string(d.propagated) + ", whole clipping " +
                  std::to_string(d.clipped) + "\n" +
                  (d.keyDiffers ? "propagated\n" + d.propagatedKey + "whole clipping\n" + d.clippedKey : std::string());
  }
  return c;
}


inline void expectSameAsFullRecompute(const Scene& scene, const ShadowSolution& incremental,
                                      const std::string& what) {
  const ShadowSolution full(scene, incremental.frame());
  const double tolerance = 1e-9 * std::max(1.0, maximumIrradiance(full));
  // The same surfaces, counted per light and type (surfaces that leave no
  // edge included: what a later frame's update starts from).
  auto surfaceCounts = [](const ShadowSolution& solution) {
    std::map<std::pair<int, int>, int> counts;
    for (const DiscontinuitySurface& s : solution.mesher().surfaces())
      if (!s.removed) ++counts[{s.lightId, static_cast<int>(s.type)}];
    return counts;
  };
  EXPECT_EQ(surfaceCounts(incremental), surfaceCounts(full)) << what << ": surfaces per (light, type)";
  const auto& meshesA = incremental.mesher().meshes();
  const auto& meshesB = full.mesher().meshes();
  ASSERT_EQ(meshesA.size(), meshesB.size());
  for (std::size_t r = 0; r < meshesA.size(); ++r) {
    ASSERT_TRUE(meshesA[r].isValid()) << what << ": receiver " << r;
    const std::vector<EdgeKey> a = edgeKeys(meshesA[r]), b = edgeKeys(meshesB[r]);
    ASSERT_EQ(a.size(), b.size()) << what << ": edge count on receiver " << r;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i].a == b[i].a && a[i].b == b[i].b) << what << ": edge " << i << " of receiver " << r;
      ASSERT_EQ(a[i].kinds, b[i].kinds) << what << ": event types of edge " << i << " of receiver " << r;
    }
    ASSERT_EQ(meshesA[r].faceCount(), meshesB[r].faceCount()) << what << ": receiver " << r;
  }
  // Every face's stored backprojection against the full one, inside and at its corners.
  std::map<std::pair<int, int>, const SolvedFace*> fullFaces;
  for (const SolvedFace& f : full.faces()) fullFaces[{f.polygonId, f.faceId}] = &f;
  std::map<std::pair<int, int>, const SolvedFace*> incrementalFaces;
  for (const SolvedFace& f : incremental.faces()) incrementalFaces[{f.polygonId, f.faceId}] = &f;
  ASSERT_EQ(incrementalFaces.size(), fullFaces.size()) << what;
  for (std::size_t r = 0; r < meshesA.size(); ++r) {
    for (const MeshFace& face : meshesA[r].faces()) {
      const auto it = incrementalFaces.find({static_cast<int>(r), face.faceId});
      ASSERT_NE(it, incrementalFaces.end()) << what << ": face without backprojection on receiver " << r;
      const int fullId = meshesB[r].locateFace(face.interiorPoint);
      ASSERT_GE(fullId, 0) << what;
      const SolvedFace& other = *fullFaces.at({static_cast<int>(r), fullId});
      std::vector<Vec3> points{toVec3(meshesA[r].chart().lift(face.interiorPoint))};
      for (const ExactPoint2& corner : face.boundary.front()) points.push_back(toVec3(meshesA[r].chart().lift(corner)));
      for (const Vec3& p : points)
        ASSERT_NEAR(incremental.faceIrradiance(*it->second, p), full.faceIrradiance(other, p), tolerance)
            << what << ": receiver " << r << " face " << face.faceId;
    }
  }
}

/// CGAL's is_valid() on every receiver arrangement.
inline void expectValidMeshes(const ShadowSolution& solution, const std::string& what) {
  const auto& meshes = solution.mesher().meshes();
  for (std::size_t r = 0; r < meshes.size(); ++r) EXPECT_TRUE(meshes[r].isValid()) << what << ": receiver " << r;
}

/// The edges of `mesh` made by surfaces of `type`, as world segments.
inline std::vector<std::pair<Vec3, Vec3>> segmentsOfType(const ReceiverMesh& mesh, EventType type) {
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (const MeshEdge& edge : mesh.edges())
    for (const EdgeSource& s : edge.sources)
      if (s.type == type) {
        segments.emplace_back(toVec3(mesh.chart().lift(edge.a)), toVec3(mesh.chart().lift(edge.b)));
        break;
      }
  return segments;
}

inline bool onSegment(const std::vector<std::pair<Vec3, Vec3>>& segments, const Vec3& p, double slack) {
  for (const auto& [a, b] : segments) {
    const Vec3 ab = b - a;
    const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
    if (norm(a + ab * t - p) <= slack) return true;
  }
  return false;
}

/// Tolerances of the comparison with the reference, relative to the frame's maximum.
struct ReferenceTolerances {
  /// Corners and face interior points in general.
  double general = 1e-9;
  /// Corners on EEE edges: those edges are chords of a conic (vertices exactly
  /// on it, chords within 1e-6 of the scene size, EeeOptions::chordTolerance),
  /// so a corner where a chord meets another edge can lie that far on the
  /// wrong side of the true event, where the face's aspect is a hair off.
  double onEeeChord = 1e-6;
  /// Corners on contact edges: where such an edge ends the irradiance has no
  /// limit (it depends on the direction of approach), and ShadowSolution
  /// evaluates a corner whose aspect does not rebuild there 1e-9 of the way
  /// towards its face's interior point, while the reference limit is taken
  /// towards the corner's triangle.
  double onContactEdge = 1e-7;
  /// Leave out corner values where the reference jumps within rounding of the
  /// point (unresolvedAt): only for scenes whose objects touch to within
  /// rounding without touching exactly.
  bool skipUnresolved = false;
  /// Only these receivers' corners and faces (PolygonIds; empty: all), for a
  /// scene where one receiver's fix is tested while another's flaw is open.
  std::vector<int> onlyPolygons;
};

struct ReferenceComparison {
  int corners = 0;          ///< distinct mesh vertices (per polygon) compared with the reference
  int eeeCorners = 0;       ///< of them on EEE chords (looser tolerance)
  int contactCorners = 0;   ///< of them on contact edges
  int limitCorners = 0;     ///< values that match the reference's limit from inside, not its point value
  int singularCorners = 0;  ///< ends of contact edges, not compared (no limit there)
  int faces = 0;            ///< faces compared at their interior point
  /// Faces whose interior point lies within rounding (1e-12 of the scene size)
  /// of the end of a contact edge: slivers between events that meet there only
  /// nearly, where irradiance has no limit; not compared, like such corners.
  int singularFaces = 0;
  /// Faces whose interior point rounds out of them (slivers narrower than
  /// rounding, between events a hair apart) and whose value there differs:
  /// beyond a jump of irradiance the face's value does not hold, and no
  /// double point inside the face exists to check it at. Not compared.
  int subRoundingFaces = 0;
  /// Corner values not matched where the reference itself jumps within
  /// rounding of the point (unresolvedAt), not compared.
  int unresolvedCorners = 0;
  int failures = 0;
  double maximum = 0.0;     ///< the frame's maximum irradiance
  double worstDeviation = 0.0;  ///< largest |mesh − reference| / maximum away from EEE chords
  double worstOnEee = 0.0;      ///< the same on EEE chords
};

/// p lies within `slack` of an end of one of the contact segments, where
/// irradiance has no limit: its value depends on the direction of approach
/// (and, in doubles, on which side of the touching plane rounding puts p).
inline bool nearContactEnd(const std::vector<std::pair<Vec3, Vec3>>& contacts, const Vec3& p, double slack) {
  for (const auto& [a, b] : contacts)
    if (norm(a - p) <= slack || norm(b - p) <= slack) return true;
  return false;
}

/// The reference changes by more than `tolerance` between p and a point
/// `slack` (rounding's scale) from it towards one of the triangles around it
/// (`around`: a point inside each): irradiance jumps within rounding of p
/// (objects touching to within rounding, without a contact in exact terms),
/// so p's double coordinates do not determine the value of the exact mesh
/// vertex they round; no comparison can be made there. Every triangle counts,
/// not only the one whose value is compared: along a sliver the step towards
/// its own inside can run along the jump. Where irradiance is continuous this
/// never holds (the gradient would have to exceed tolerance / slack, 1e3 of
/// the maximum per scene size).
inline bool unresolvedAt(const ReferenceIrradiance& reference, const Vec3& p,
                         const std::vector<std::pair<double, Vec3>>& around, int polygonId, double slack,
                         double tolerance) {
  const double atPoint = reference.irradiance(p, polygonId);
  for (const auto& [value, inside] : around) {
    (void)value;
    const Vec3 towards = inside - p;
    const double length = norm(towards);
    if (!(length > 0)) continue;
    const Vec3 q = p + towards * (slack / length);
    if (std::fabs(reference.irradiance(q, polygonId) - atPoint) > tolerance) return true;
  }
  return false;
}

/// The reference's limit at p from inside the triangle towards `inside`
/// (Richardson extrapolation of two steps a millionth of the way in): what a
/// mesh vertex holds where irradiance jumps at p (contact, an edge resting on
/// another polygon), and the point value wherever irradiance is continuous.
inline double referenceLimit(const ReferenceIrradiance& reference, const Vec3& p, const Vec3& inside, int polygonId) {
  const Vec3 step = (inside - p) * 1e-6;
  const double far = reference.irradiance(p + step, polygonId), near = reference.irradiance(p + step * 0.5, polygonId);
  return 2.0 * near - far;
}

/// Every lit-triangle corner finite and equal to the exact reference
/// irradiance, to the tolerances (relative to the frame's maximum): to the
/// reference at the point, or, where irradiance jumps at the point (a contact),
/// to the reference's limit from inside the corner's triangle, which is what a
/// mesh vertex holds. Then every face's backprojection at its interior point
/// against the reference. A failure names the event types of the edges
/// through the point.
inline ReferenceComparison expectIrradianceMatchesReference(const Scene& scene, const ShadowSolution& solution,
                                                            const ReferenceTolerances& tolerances,
                                                            const std::string& what) {
  ReferenceComparison c;
  const ReferenceIrradiance reference(scene, solution.frame());
  const auto& meshes = solution.mesher().meshes();
  std::vector<std::array<std::vector<std::pair<Vec3, Vec3>>, 7>> byType(meshes.size());
  for (std::size_t r = 0; r < meshes.size(); ++r)
    for (int t = 0; t < 7; ++t) byType[r][t] = segmentsOfType(meshes[r], static_cast<EventType>(t));
  const double slack = 1e-12 * scene.size;
  // Each distinct corner: the values it takes in the triangles around it, with
  // a point inside each of those triangles.
  std::map<std::tuple<int, double, double, double>, std::vector<std::pair<double, Vec3>>> corners;
  for (const LitTriangle& t : solution.litTriangles()) {
    const Vec3 centroid = (t.corners[0] + t.corners[1] + t.corners[2]) / 3.0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(std::isfinite(t.irradiance[k])) << what << ": polygon " << t.polygonId << " at " << t.corners[k];
      corners[{t.polygonId, t.corners[k].x, t.corners[k].y, t.corners[k].z}].emplace_back(t.irradiance[k], centroid);
    }
  }
  struct Compared {
    int polygonId;
    Vec3 p;
    std::vector<std::pair<double, Vec3>> values;
    double exact;
    bool onEee, onContact;
  };
  std::vector<Compared> compared;
  auto compares = [&](int polygonId) {
    const auto& only = tolerances.onlyPolygons;
    return only.empty() || std::find(only.begin(), only.end(), polygonId) != only.end();
  };
  for (const auto& [key, values] : corners) {
    const auto& [polygonId, x, y, z] = key;
    if (!compares(polygonId)) continue;
    const Vec3 p{x, y, z};
    const auto& segments = byType[static_cast<std::size_t>(polygonId)];
    const bool onContact = onSegment(segments[static_cast<int>(EventType::Contact)], p, slack);
    // Where a contact edge ends, irradiance has no limit: its value depends on
    // the direction of approach (and, in doubles, on which side of the touching
    // plane rounding puts the point), so neither side is the reference there.
    if (nearContactEnd(segments[static_cast<int>(EventType::Contact)], p, slack)) {
      ++c.singularCorners;
      continue;
    }
    const bool onEee = onSegment(segments[static_cast<int>(EventType::EeeLightEdge)], p, slack) ||
                       onSegment(segments[static_cast<int>(EventType::EeeOccluders)], p, slack);
    compared.push_back({polygonId, p, values, reference.irradiance(p, polygonId), onEee, onContact});
    c.maximum = std::max(c.maximum, compared.back().exact);
  }
  c.maximum = std::max(c.maximum, maximumIrradiance(solution));
  for (const Compared& k : compared) {
    ++c.corners;
    c.eeeCorners += k.onEee;
    c.contactCorners += k.onContact;
    const double relative = std::max(k.onEee ? tolerances.onEeeChord : tolerances.general,
                                     k.onContact ? tolerances.onContactEdge : tolerances.general);
    const double tolerance = relative * c.maximum;
    double& worst = k.onEee ? c.worstOnEee : c.worstDeviation;
    for (const auto& [value, inside] : k.values) {
      double deviation = std::fabs(value - k.exact);
      if (deviation > tolerance) {
        const double limit = referenceLimit(reference, k.p, inside, k.polygonId);
        if (std::fabs(value - limit) <= tolerance) ++c.limitCorners;
        deviation = std::min(deviation, std::fabs(value - limit));
      }
      if (deviation > tolerance && tolerances.skipUnresolved && unresolvedAt(reference, k.p, k.values, k.polygonId, slack, tolerance)) {
        ++c.unresolvedCorners;
        continue;
      }
      worst = std::max(worst, deviation / c.maximum);
      if (deviation <= tolerance) continue;
      ++c.failures;
      std::string through;
      for (int t = 0; t < 7; ++t)
        if (onSegment(byType[static_cast<std::size_t>(k.polygonId)][t], k.p, slack))
          through += " " + std::to_string(t);
      ADD_FAILURE() << what << ": polygon " << k.polygonId << " at " << k.p << ": mesh " << value << ", reference "
                    << k.exact << " (" << deviation / c.maximum
                    << " of the maximum, also from inside); edge types through the point:" << through;
      break;
    }
  }
  std::map<std::pair<int, int>, const SolvedFace*> solved;
  for (const SolvedFace& f : solution.faces()) solved[{f.polygonId, f.faceId}] = &f;
  for (std::size_t r = 0; r < meshes.size(); ++r)
    for (const MeshFace& face : meshes[r].faces()) {
      if (!compares(static_cast<int>(r))) continue;
      const auto it = solved.find({static_cast<int>(r), face.faceId});
      EXPECT_NE(it, solved.end()) << what << ": receiver " << r << " face " << face.faceId << " not solved";
      if (it == solved.end()) continue;
      const Vec3 p = toVec3(meshes[r].chart().lift(face.interiorPoint));
      if (nearContactEnd(byType[r][static_cast<int>(EventType::Contact)], p, slack)) {
        ++c.singularFaces;
        continue;
      }
      const double value = solution.faceIrradiance(*it->second, p);
      ++c.faces;
      EXPECT_TRUE(std::isfinite(value)) << what << ": receiver " << r << " face " << face.faceId;
      const double exactValue = reference.irradiance(p, static_cast<int>(r));
      if (std::fabs(value - exactValue) > tolerances.general * c.maximum &&
          meshes[r].locateFace(meshes[r].chart().toChart(p)) != face.faceId) {
        ++c.subRoundingFaces;
        continue;
      }
      c.worstDeviation = std::max(c.worstDeviation, std::fabs(value - exactValue) / c.maximum);
      EXPECT_NEAR(value, exactValue, tolerances.general * c.maximum)
          << what << ": receiver " << r << " face " << face.faceId << " at " << p;
    }
  return c;
}

}  // namespace penumbra::test
