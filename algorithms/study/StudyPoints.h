#pragma once
// Where the study compares methods: random points over all receivers (what
// a uniform sample of the scene sees), points close to the discontinuity
// edges of the mesh (where shadows change and interpolation suffers most),
// and the vertices of the mesh (where a mesh's values are computed).

#include <cstdint>
#include <vector>

#include "meshing/ShadowSolution.h"
#include "scene/Scene.h"

namespace penumbra::study {

struct StudyPoint {
  Vec3 position;
  int polygonId = -1;
};

/// `count` points uniformly distributed by area over every polygon of `frame`
/// (each polygon's ear triangles), deterministic for a seed.
std::vector<StudyPoint> randomPointsOnPolygons(const FrameGeometry& frame, int count, std::uint64_t seed);

/// `count` points at in-plane distances in (0.05, 1] x maxDistance from the
/// discontinuity edges of `mesh` (edges shared by triangles of two different
/// faces of one polygon; the polygons' outlines are not among them), on a
/// random side, the edges chosen by length. Points that would leave the
/// polygon are drawn again (at most 20 times each). Empty when the mesh has
/// no such edge.
std::vector<StudyPoint> pointsNearDiscontinuityEdges(const FrameGeometry& frame,
                                                     const std::vector<LitTriangle>& mesh, int count,
                                                     double maxDistance, std::uint64_t seed);

/// The distinct corners of `mesh` (per polygon), in the order first seen.
std::vector<StudyPoint> meshVertices(const std::vector<LitTriangle>& mesh);

/// Up to `count` of `points`, chosen at random without repetition (all of
/// them, in order, when there are no more than `count`).
std::vector<StudyPoint> sampleOf(const std::vector<StudyPoint>& points, int count, std::uint64_t seed);

}  // namespace penumbra::study
