#include "meshing/BackprojectionPropagation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include "events/EeeCasting.h"
#include "irradiance/AspectEvaluation.h"
#include "meshing/AspectEdit.h"

namespace penumbra {

namespace {

/// Adds the seconds from construction to destruction to a counter.
class ScopedSeconds {
 public:
  explicit ScopedSeconds(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~ScopedSeconds() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedSeconds(const ScopedSeconds&) = delete;
  ScopedSeconds& operator=(const ScopedSeconds&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

BackprojectionCounts& BackprojectionCounts::operator+=(const BackprojectionCounts& o) {
  clipped += o.clipped;
  carried += o.carried;
  edited += o.edited;
  editedStrips += o.editedStrips;
  for (std::size_t i = 0; i < editRefused.size(); ++i) editRefused[i] += o.editRefused[i];
  reclipped += o.reclipped;
  hiddenParts += o.hiddenParts;
  secondsClipping += o.secondsClipping;
  secondsCarrying += o.secondsCarrying;
  secondsEditing += o.secondsEditing;
  return *this;
}

BackprojectionPropagation::BackprojectionPropagation(const Scene& scene, const FrameGeometry& frame,
                                                     const SceneTopology& topology,
                                                     const ReferenceIrradiance& reference,
                                                     const std::vector<DiscontinuitySurface>& surfaces,
                                                     bool editAcrossEvents, bool reclipAcrossEvents)
    : scene_(scene),
      frame_(frame),
      topology_(topology),
      reference_(reference),
      surfaces_(surfaces),
      editAcrossEvents_(editAcrossEvents),
      reclipAcrossEvents_(reclipAcrossEvents) {
  if (editAcrossEvents_) editContext_ = std::make_unique<AspectEditContext>(frame, topology, scene.size);
  if (!reclipAcrossEvents_) return;  // only reclipping looks objects up by their vertices
  for (const ScenePolygon& polygon : frame.polygons)
    for (const Vec3& v : polygon.vertices) {
      std::vector<int>& objects = objectsAt_[v];
      if (std::find(objects.begin(), objects.end(), polygon.objectIndex) == objects.end())
        objects.push_back(polygon.objectIndex);
    }
}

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
    const ScopedSeconds timed(counts.secondsClipping);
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

/// The surfaces of light l the edges hold events of (nothing if none, or
/// if they hold a contact or an event of no light).
std::optional<std::vector<int>> eventsOfLight(const std::vector<const MeshEdge*>& edges, int l) {
  std::vector<int> events;
  for (const MeshEdge* edge : edges)
    for (const EdgeSource& source : edge->sources) {
      if (source.surfaceId < 0 || (source.lightId >= 0 && source.lightId != l)) continue;
      if (source.lightId < 0) return std::nullopt;
      if (std::find(events.begin(), events.end(), source.surfaceId) == events.end()) events.push_back(source.surfaceId);
    }
  if (events.empty()) return std::nullopt;
  return events;
}

/// The sets of events an edit from a neighbour across `edges` may try:
/// each edge's own (faces that meet along several edges differ by what
/// crossing any one of them changes), fewest events first, then all of
/// them together (a strip whose EV surfaces lie on different edges).
std::vector<std::vector<int>> eventSetsOfLight(const std::vector<const MeshEdge*>& edges, int l) {
  std::vector<std::vector<int>> sets;
  auto add = [&](std::optional<std::vector<int>> events) {
    if (!events) return;
    std::sort(events->begin(), events->end());
    if (std::find(sets.begin(), sets.end(), *events) == sets.end()) sets.push_back(std::move(*events));
  };
  if (edges.size() > 1)
    for (const MeshEdge* edge : edges) add(eventsOfLight({edge}, l));
  std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  add(eventsOfLight(edges, l));
  return sets;
}

}  // namespace

bool BackprojectionPropagation::changesLocally(const std::vector<EdgeSource>& sources) const {
  for (const EdgeSource& source : sources) {
    if (source.surfaceId < 0) continue;
    const DiscontinuitySurface& surface = surfaces_.at(static_cast<std::size_t>(source.surfaceId));
    const SurfaceGenerators& g = surface.generators;
    const bool generated = g.lightVertex >= 0 || g.lightEdge >= 0 || !g.vertices.empty() || !g.edges.empty();
    if (source.type == EventType::Contact || !generated) return false;
  }
  return true;
}

std::optional<std::vector<int>> BackprojectionPropagation::objectsToReclip(
    const VisibleRegion& aspect, const std::vector<const MeshEdge*>& edges) const {
  std::vector<int> objects;
  using Kind = RegionVertexLabel::Kind;
  for (const RegionLoop& loop : aspect.loops)
    for (const RegionVertexLabel& label : loop.labels) {
      // A boundary no occluder feature names (a polygon cut by the light's
      // plane, clipped there): which object made it is not known.
      const bool occluderKind = label.kind != Kind::LightVertex && label.kind != Kind::HorizonVertex;
      if (occluderKind && label.features.empty()) return std::nullopt;
      for (const Vec3& feature : label.features)
        if (const auto it = objectsAt_.find(feature); it != objectsAt_.end())
          objects.insert(objects.end(), it->second.begin(), it->second.end());
    }
  for (const MeshEdge* edge : edges)
    for (const EdgeSource& source : edge->sources)
      if (source.surfaceId >= 0 && (source.lightId < 0 || source.lightId == aspect.lightIndex)) {
        const DiscontinuitySurface& surface = surfaces_.at(static_cast<std::size_t>(source.surfaceId));
        objects.insert(objects.end(), surface.objects.begin(), surface.objects.end());
      }
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  return objects;
}

namespace {

/// The summed length of the edges between two faces (doubles: a measure, not a decision).
double borderLength(const std::vector<const MeshEdge*>& edges) {
  double length = 0.0;
  for (const MeshEdge* edge : edges) length += std::sqrt(CGAL::to_double(CGAL::squared_distance(edge->a, edge->b)));
  return length;
}

}  // namespace

std::vector<SolvedFace> BackprojectionPropagation::propagate(
    const ReceiverMesh& mesh, const std::vector<MeshFace>& faces, const std::vector<int>& wanted,
    const std::function<const SolvedFace*(int faceId)>& known, const std::vector<bool>& solveLight,
    BackprojectionCounts& counts) const {
  std::map<int, const MeshFace*> faceById;
  for (const MeshFace& face : faces) faceById[face.faceId] = &face;
  const std::set<int> wantedSet(wanted.begin(), wanted.end());
  // The edges of the wanted faces are all the adjacency read below.
  const std::vector<MeshEdge> edges = mesh.edgesOfFaces(wantedSet);
  std::map<int, std::vector<std::pair<int, const MeshEdge*>>> adjacent;  // face → (neighbour, edge)
  for (const MeshEdge& edge : edges) {
    if (edge.leftFaceId < 0 || edge.rightFaceId < 0 || edge.leftFaceId == edge.rightFaceId) continue;
    adjacent[edge.leftFaceId].emplace_back(edge.rightFaceId, &edge);
    adjacent[edge.rightFaceId].emplace_back(edge.leftFaceId, &edge);
  }
  std::map<int, SolvedFace> solved;
  auto solvedFace = [&](int faceId) -> const SolvedFace* {
    if (const auto it = solved.find(faceId); it != solved.end()) return &it->second;
    return wantedSet.count(faceId) ? nullptr : known(faceId);
  };
  const Vec3& normal = frame_.polygons.at(static_cast<std::size_t>(mesh.polygonId())).normal;

  const std::size_t lightCount = solveLight.size();
  // The solved neighbours of a face and the edges to each, by the
  // neighbour's face id: the order decides which neighbour an aspect comes
  // from, so it must not be the addresses'. `skip`: neighbours already tried.
  using Between = std::map<int, std::pair<const SolvedFace*, std::vector<const MeshEdge*>>>;
  // A neighbour met only along a border shorter than the EEE polylines'
  // chord tolerance says nothing about the face: where curves end at one
  // EEEE line, their polylines end a hair apart, and the sliver faces there
  // touch faces the border's events do not separate from them (session 25:
  // on stepped-tower, edits from such a sliver gave 1,573 floor vertices
  // values off by up to 17 % of the maximum).
  const double shortestBorder = kEeeChordTolerance * scene_.size;
  auto solvedNeighbours = [&](int faceId, const std::set<int>* skip) {
    Between between;
    for (const auto& [neighbour, edge] : adjacent[faceId])
      if (const SolvedFace* other = solvedFace(neighbour); other && !(skip && skip->count(neighbour))) {
        between[neighbour].first = other;
        between[neighbour].second.push_back(edge);
      }
    for (auto it = between.begin(); it != between.end();)
      it = borderLength(it->second.second) < shortestBorder ? between.erase(it) : std::next(it);
    return between;
  };

  // Light l's aspect at a face's point from a neighbour, carried or edited
  // (nothing clipped); nothing if every neighbour refuses.
  auto fromNeighbours = [&](const Between& between, int l, const Vec3& point) -> std::optional<VisibleRegion> {
    for (const auto& [neighbourId, neighbour] : between) {
      const auto& [other, sharedEdges] = neighbour;
      bool event = false;
      for (const MeshEdge* edge : sharedEdges) event = event || hasEventOfLight(edge->sources, l);
      if (event) continue;
      const ScopedSeconds timed(counts.secondsCarrying);
      if (std::optional<VisibleRegion> aspect = moveAspect(other->aspects[l], scene_.lights[l], point, normal)) {
        ++counts.carried;
        return aspect;
      }
    }
    // Across one event of the light (or a strip): the neighbour's aspect edited by it.
    for (const auto& [neighbourId, neighbour] : between) {
      if (!editAcrossEvents_) break;
      const std::vector<std::vector<int>> eventSets = eventSetsOfLight(neighbour.second, l);
      if (eventSets.empty()) {  // none (carrying failed), or contacts between them
        bool any = false;
        for (const MeshEdge* edge : neighbour.second) any = any || hasEventOfLight(edge->sources, l);
        if (any) ++counts.editRefused[static_cast<std::size_t>(AspectEditRefusal::EventKind)];
        continue;
      }
      for (const std::vector<int>& events : eventSets) {
        const ScopedSeconds timed(counts.secondsEditing);
        std::vector<const DiscontinuitySurface*> eventSurfaces;
        for (int id : events) eventSurfaces.push_back(&surfaces_.at(static_cast<std::size_t>(id)));
        AspectEditResult edit =
            editAspectAcrossEvents(neighbour.first->aspects[l], mesh.solvePoint(*faceById.at(neighbourId)),
                                   eventSurfaces, scene_.lights[l], *editContext_, point,
                                   frame_.polygons.at(static_cast<std::size_t>(mesh.polygonId())));
        if (edit.aspect) {
          ++counts.edited;
          if (edit.strip) ++counts.editedStrips;
          return std::move(edit.aspect);
        }
        ++counts.editRefused[static_cast<std::size_t>(edit.refusal)];
      }
    }
    return std::nullopt;
  };

  // Light l's aspect where no neighbour gives it: the whole clipping, or
  // with Reclip, from the neighbour with the longest shared boundary among
  // those the edges to which change the light locally, clipping S again.
  // (Near a point where EEE curves cross, their polylines, chords within
  // the tolerance, can leave a sliver of one curve between faces the other
  // curve separates in exact terms: not a crossing to trust.)
  auto clipped = [&](const Between& between, int l, const Vec3& point) {
    const SolvedFace* other = nullptr;
    const std::vector<const MeshEdge*>* sharedEdges = nullptr;
    double longest = 0.0;
    for (const auto& [neighbourId, neighbour] : between) {
      if (!reclipAcrossEvents_) break;
      bool local = true;
      for (const MeshEdge* edge : neighbour.second) local = local && changesLocally(edge->sources);
      const double length = borderLength(neighbour.second);
      if (local && length > longest) {
        other = neighbour.first;
        sharedEdges = &neighbour.second;
        longest = length;
      }
    }
    const std::optional<std::vector<int>> objects =
        other ? objectsToReclip(other->aspects[l], *sharedEdges) : std::nullopt;
    const ScopedSeconds timed(counts.secondsClipping);
    if (!objects) {
      ++counts.clipped;
      return reference_.visibleRegion(point, mesh.polygonId(), l);
    }
    const VisibleRegion& from = other->aspects[l];
    std::set<std::string> knownLoops;
    for (const RegionLoop& loop : from.loops) knownLoops.insert(loopKey(loop));
    ++counts.reclipped;
    return reference_.visibleRegionAmong(point, mesh.polygonId(), l, *objects,
                                         [&](const std::string& key) { return knownLoops.count(key) > 0; },
                                         counts.hiddenParts);
  };

  // A face every solved neighbour of which refuses waits: a neighbour
  // solved later may carry or edit its aspect. What it has so far is kept,
  // per light, with the neighbours tried.
  struct Waiting {
    std::vector<std::optional<VisibleRegion>> aspects;
    std::set<int> tried;
  };
  std::map<int, Waiting> waiting;
  std::map<int, std::size_t> positionOf;  // in `wanted`
  for (std::size_t i = 0; i < wanted.size(); ++i) positionOf.emplace(wanted[i], i);
  std::set<std::size_t> waitingOrder;  // the waiting faces' positions
  auto finish = [&](int faceId, Waiting& w) {
    SolvedFace face;
    face.polygonId = mesh.polygonId();
    face.faceId = faceId;
    for (std::size_t l = 0; l < lightCount; ++l) {
      if (w.aspects[l]) {
        face.aspects.push_back(std::move(*w.aspects[l]));
      } else {
        face.aspects.emplace_back().lightIndex = static_cast<int>(l);
      }
    }
    solved.emplace(faceId, std::move(face));
    waiting.erase(faceId);
    waitingOrder.erase(positionOf.at(faceId));
  };
  // Tries the neighbours not tried yet; true when the face is solved.
  auto attempt = [&](int faceId) {
    Waiting& w = waiting[faceId];
    if (w.aspects.empty()) {
      w.aspects.resize(lightCount);
      waitingOrder.insert(positionOf.at(faceId));
    }
    const Between between = solvedNeighbours(faceId, &w.tried);
    const Vec3 point = mesh.solvePoint(*faceById.at(faceId));
    bool complete = true;
    for (std::size_t l = 0; l < lightCount; ++l) {
      if (!solveLight[l] || w.aspects[l]) continue;
      w.aspects[l] = fromNeighbours(between, static_cast<int>(l), point);
      complete = complete && w.aspects[l].has_value();
    }
    for (const auto& entry : between) w.tried.insert(entry.first);
    if (complete) finish(faceId, w);
    return complete;
  };
  // Clips what a waiting face still lacks.
  auto force = [&](int faceId) {
    Waiting& w = waiting.at(faceId);
    const Between between = solvedNeighbours(faceId, nullptr);
    const Vec3 point = mesh.solvePoint(*faceById.at(faceId));
    for (std::size_t l = 0; l < lightCount; ++l)
      if (solveLight[l] && !w.aspects[l]) w.aspects[l] = clipped(between, static_cast<int>(l), point);
    finish(faceId, w);
  };

  // Breadth first from the faces next to a solved one. When every face
  // left waits (or none is next to a solved one), the first waiting face in
  // `wanted` order is clipped, or else the first unsolved one is seeded.
  std::deque<int> queue;
  auto enqueueNeighbours = [&](int faceId) {
    for (const auto& [neighbour, edge] : adjacent[faceId])
      if (wantedSet.count(neighbour) && !solved.count(neighbour)) queue.push_back(neighbour);
  };
  for (int faceId : wanted)
    for (const auto& [neighbour, edge] : adjacent[faceId])
      if (solvedFace(neighbour)) {
        queue.push_back(faceId);
        break;
      }
  std::size_t nextSeed = 0;
  while (solved.size() < wantedSet.size()) {
    if (!queue.empty()) {
      const int faceId = queue.front();
      queue.pop_front();
      if (solved.count(faceId)) continue;
      // Reclipping does not wait (see the header).
      if (!attempt(faceId)) {
        if (!reclipAcrossEvents_) continue;
        force(faceId);
      }
      enqueueNeighbours(faceId);
      continue;
    }
    int faceId;
    if (!waitingOrder.empty()) {
      faceId = wanted[*waitingOrder.begin()];
      force(faceId);
    } else {
      while (solved.count(wanted[nextSeed])) ++nextSeed;
      faceId = wanted[nextSeed];
      solved.emplace(faceId, seed(mesh, *faceById.at(faceId), solveLight, counts));
    }
    enqueueNeighbours(faceId);
  }

  std::vector<SolvedFace> out;
  out.reserve(wanted.size());
  for (int faceId : wanted) out.push_back(std::move(solved.at(faceId)));
  return out;
}

}  // namespace penumbra
