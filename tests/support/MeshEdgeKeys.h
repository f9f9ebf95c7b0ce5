#pragma once
// A receiver mesh's edges as exactly comparable keys (coordinates, event
// types, lights, in a canonical order) and a solution's largest irradiance:
// what every incremental == full comparison needs, in the tests and in the
// fuzz and soak tools alike (no gtest here).

#include <algorithm>
#include <utility>
#include <vector>

#include "meshing/ShadowSolution.h"

namespace penumbra::test {

struct EdgeKey {
  ExactPoint2 a, b;
  std::vector<std::pair<int, int>> kinds;  // (event type, light), sorted
};

/// The edges of a mesh in a canonical order (exact lexicographic).
inline std::vector<EdgeKey> edgeKeys(const ReceiverMesh& mesh) {
  std::vector<EdgeKey> keys;
  for (const MeshEdge& edge : mesh.edges()) {
    EdgeKey key{edge.a, edge.b, {}};
    for (const EdgeSource& s : edge.sources) key.kinds.emplace_back(static_cast<int>(s.type), s.lightId);
    std::sort(key.kinds.begin(), key.kinds.end());
    keys.push_back(std::move(key));
  }
  std::sort(keys.begin(), keys.end(), [](const EdgeKey& x, const EdgeKey& y) {
    if (x.a != y.a) return CGAL::compare_xy(x.a, y.a) == CGAL::SMALLER;
    if (x.b != y.b) return CGAL::compare_xy(x.b, y.b) == CGAL::SMALLER;
    return x.kinds < y.kinds;
  });
  return keys;
}

/// The largest irradiance of any face's backprojection at its seed point.
inline double maximumIrradiance(const ShadowSolution& solution) {
  double maximum = 0.0;
  for (const SolvedFace& face : solution.faces())
    for (const VisibleRegion& aspect : face.aspects) maximum = std::max(maximum, aspect.irradiance);
  return maximum;
}

}  // namespace penumbra::test
