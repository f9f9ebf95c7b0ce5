#include "meshing/BackprojectionPropagation.h"

#include <deque>
#include <map>
#include <optional>
#include <set>

#include "irradiance/AspectEvaluation.h"

namespace penumbra {

BackprojectionCounts& BackprojectionCounts::operator+=(const BackprojectionCounts& o) {
  clipped += o.clipped;
  carried += o.carried;
  return *this;
}

BackprojectionPropagation::BackprojectionPropagation(const Scene& scene, const FrameGeometry& frame,
                                                     const ReferenceIrradiance& reference)
    : scene_(scene), frame_(frame), reference_(reference) {}

namespace {

/// A face's backprojections, one per light: `solve(l, point)` for the
/// lights `solveLight` asks for, empty (zero) for the others.
template <typename SolveLight>
SolvedFace solveFace(const ReceiverMesh& mesh, const MeshFace& face, const std::vector<bool>& solveLight,
                     const SolveLight& solve) {
  SolvedFace solved;
  solved.polygonId = mesh.polygonId();
  solved.faceId = face.faceId;
  const Vec3 point = mesh.solvePoint(face);
  for (int l = 0; l < static_cast<int>(solveLight.size()); ++l) {
    if (solveLight[l]) {
      solved.aspects.push_back(solve(l, point));
    } else {
      solved.aspects.emplace_back().lightIndex = l;
    }
  }
  return solved;
}

}  // namespace

SolvedFace BackprojectionPropagation::seed(const ReceiverMesh& mesh, const MeshFace& face,
                                           const std::vector<bool>& solveLight, BackprojectionCounts& counts) const {
  return solveFace(mesh, face, solveLight, [&](int l, const Vec3& point) {
    ++counts.clipped;
    return reference_.visibleRegion(point, mesh.polygonId(), l);
  });
}

namespace {

/// Whether an edge's sources hold an event of light l (contacts, with no
/// light, change what every light sees).
bool hasEventOfLight(const std::vector<EdgeSource>& sources, int l) {
  for (const EdgeSource& source : sources)
    if (source.surfaceId >= 0 && (source.lightId < 0 || source.lightId == l)) return true;
  return false;
}

}  // namespace

std::vector<SolvedFace> BackprojectionPropagation::propagate(
    const ReceiverMesh& mesh, const std::vector<MeshFace>& faces, const std::vector<int>& wanted,
    const std::function<const SolvedFace*(int faceId)>& known, const std::vector<bool>& solveLight,
    BackprojectionCounts& counts) const {
  std::map<int, const MeshFace*> faceById;
  for (const MeshFace& face : faces) faceById[face.faceId] = &face;
  const std::vector<MeshEdge> edges = mesh.edges();
  std::map<int, std::vector<std::pair<int, const MeshEdge*>>> adjacent;  // face → (neighbour, edge)
  for (const MeshEdge& edge : edges) {
    if (edge.leftFaceId < 0 || edge.rightFaceId < 0 || edge.leftFaceId == edge.rightFaceId) continue;
    adjacent[edge.leftFaceId].emplace_back(edge.rightFaceId, &edge);
    adjacent[edge.rightFaceId].emplace_back(edge.leftFaceId, &edge);
  }
  const std::set<int> wantedSet(wanted.begin(), wanted.end());
  std::map<int, SolvedFace> solved;
  auto solvedFace = [&](int faceId) -> const SolvedFace* {
    if (const auto it = solved.find(faceId); it != solved.end()) return &it->second;
    return wantedSet.count(faceId) ? nullptr : known(faceId);
  };
  const Vec3& normal = frame_.polygons.at(static_cast<std::size_t>(mesh.polygonId())).normal;

  auto solveFromNeighbours = [&](const MeshFace& face) {
    // Per solved neighbour, the edges between them (a face can meet another
    // along several), by the neighbour's face id: the order decides which
    // neighbour an aspect is carried from, so it must not be the addresses'.
    std::map<int, std::pair<const SolvedFace*, std::vector<const MeshEdge*>>> between;
    for (const auto& [neighbour, edge] : adjacent[face.faceId])
      if (const SolvedFace* other = solvedFace(neighbour)) {
        between[neighbour].first = other;
        between[neighbour].second.push_back(edge);
      }
    return solveFace(mesh, face, solveLight, [&](int l, const Vec3& point) {
      for (const auto& [neighbourId, neighbour] : between) {
        const auto& [other, sharedEdges] = neighbour;
        bool event = false;
        for (const MeshEdge* edge : sharedEdges) event = event || hasEventOfLight(edge->sources, l);
        if (event) continue;
        if (std::optional<VisibleRegion> aspect = moveAspect(other->aspects[l], scene_.lights[l], point, normal)) {
          ++counts.carried;
          return std::move(*aspect);
        }
      }
      ++counts.clipped;
      return reference_.visibleRegion(point, mesh.polygonId(), l);
    });
  };

  // Breadth first from the faces next to a solved one; a part with none is seeded.
  std::deque<int> queue;
  for (int faceId : wanted)
    for (const auto& [neighbour, edge] : adjacent[faceId])
      if (solvedFace(neighbour)) {
        queue.push_back(faceId);
        break;
      }
  std::size_t nextSeed = 0;
  while (solved.size() < wantedSet.size()) {
    int faceId;
    if (!queue.empty()) {
      faceId = queue.front();
      queue.pop_front();
      if (solved.count(faceId)) continue;
      solved.emplace(faceId, solveFromNeighbours(*faceById.at(faceId)));
    } else {
      while (solved.count(wanted[nextSeed])) ++nextSeed;
      faceId = wanted[nextSeed];
      solved.emplace(faceId, seed(mesh, *faceById.at(faceId), solveLight, counts));
    }
    for (const auto& [neighbour, edge] : adjacent[faceId])
      if (wantedSet.count(neighbour) && !solved.count(neighbour)) queue.push_back(neighbour);
  }

  std::vector<SolvedFace> out;
  out.reserve(wanted.size());
  for (int faceId : wanted) out.push_back(std::move(solved.at(faceId)));
  return out;
}

}  // namespace penumbra
