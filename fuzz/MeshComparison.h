#pragma once
// Comparing a solution with a full build of its frame, exactly (the fuzz and
// soak tools; tests/support/SolutionChecks.h is the gtest version).

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "../tests/support/MeshEdgeKeys.h"
#include "meshing/ShadowSolution.h"

namespace penumbra::robustness {

using test::EdgeKey;
using test::edgeKeys;

/// Empty when `incremental` equals a full build of its frame; else what differs.
inline std::string compareWithFull(const Scene& scene, const ShadowSolution& incremental) {
  const ShadowSolution full(scene, incremental.frame());
  const auto& a = incremental.mesher().meshes();
  const auto& b = full.mesher().meshes();
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (!a[r].isValid()) return "receiver " + std::to_string(r) + " is not a valid arrangement";
    const std::vector<EdgeKey> ea = edgeKeys(a[r]), eb = edgeKeys(b[r]);
    if (ea.size() != eb.size() || a[r].faceCount() != b[r].faceCount())
      return "receiver " + std::to_string(r) + ": " + std::to_string(ea.size()) + " edges / " +
             std::to_string(a[r].faceCount()) + " faces vs " + std::to_string(eb.size()) + " / " +
             std::to_string(b[r].faceCount());
    for (std::size_t i = 0; i < ea.size(); ++i)
      if (!(ea[i].a == eb[i].a && ea[i].b == eb[i].b) || ea[i].kinds != eb[i].kinds)
        return "receiver " + std::to_string(r) + ": edge " + std::to_string(i) + " differs";
  }
  double maximum = 0.0;
  for (const SolvedFace& f : full.faces())
    for (const VisibleRegion& v : f.aspects) maximum = std::max(maximum, v.irradiance);
  std::map<std::pair<int, int>, const SolvedFace*> fullFaces, incrementalFaces;
  for (const SolvedFace& f : full.faces()) fullFaces[{f.polygonId, f.faceId}] = &f;
  for (const SolvedFace& f : incremental.faces()) incrementalFaces[{f.polygonId, f.faceId}] = &f;
  for (std::size_t r = 0; r < a.size(); ++r)
    for (const MeshFace& face : a[r].faces()) {
      const int fullId = b[r].locateFace(face.interiorPoint);
      const auto ia = incrementalFaces.find({static_cast<int>(r), face.faceId});
      const auto ib = fullFaces.find({static_cast<int>(r), fullId});
      if (ia == incrementalFaces.end() || ib == fullFaces.end())
        return "receiver " + std::to_string(r) + ": face " + std::to_string(face.faceId) + " unmatched";
      const Vec3 p = toVec3(a[r].chart().lift(face.interiorPoint));
      const double ei = incremental.faceIrradiance(*ia->second, p), ef = full.faceIrradiance(*ib->second, p);
      if (!(std::fabs(ei - ef) <= 1e-9 * std::max(1.0, maximum)))
        return "receiver " + std::to_string(r) + ": face " + std::to_string(face.faceId) + " irradiance " +
               std::to_string(ei) + " vs " + std::to_string(ef);
    }
  return "";
}

}  // namespace penumbra::robustness
