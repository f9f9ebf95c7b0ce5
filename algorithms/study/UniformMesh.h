#pragma once
// The "no discontinuity mesh" alternative: every polygon cut into a regular
// triangle mesh of a given spacing, exact irradiance at its vertices,
// linear in between. It ignores where the shadows are, so its error
// concentrates at their boundaries; the study measures how much.

#include <functional>
#include <vector>

#include "meshing/ShadowSolution.h"
#include "scene/Scene.h"

namespace penumbra::study {

struct UniformMesh {
  std::vector<LitTriangle> triangles;  ///< frameFaceId = the polygon's triangle of its ear clipping
  long long vertexEvaluations = 0;     ///< calls of the evaluator
};

/// Each polygon of `frame` is ear-clipped (geometry/PolygonTriangulation.h)
/// and each of its triangles split into k x k similar triangles, k = the
/// longest edge over `spacing`, rounded up (at least 1). Vertices are
/// evaluated once per ear triangle by `irradiance(p, polygonId)`.
/// `progress(fraction)` is called per polygon; returning false stops with
/// OperationCancelled. Throws std::invalid_argument unless spacing > 0.
UniformMesh buildUniformMesh(const FrameGeometry& frame, double spacing,
                             const std::function<double(const Vec3&, int)>& irradiance,
                             const std::function<bool(double)>& progress = {});

}  // namespace penumbra::study
