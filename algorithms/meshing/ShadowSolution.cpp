#include "meshing/ShadowSolution.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <set>
#include <map>
#include <optional>

#include "irradiance/AspectEvaluation.h"
#include "irradiance/Lambert.h"
#include "scene/SceneError.h"
#include "meshing/MotionVolumeBuilder.h"

namespace penumbra {

namespace {

/// The mesher's options with its progress mapped to the first half.
MesherOptions meshOnly(MesherOptions options) {
  if (options.progress) {
    auto outer = options.progress;
    options.progress = [outer](double f) { return outer(0.5 * f); };
  }
  return options;
}

}  // namespace

struct ShadowSolution::Impl {
  const Scene& scene;
  FrameGeometry frame;
  MesherOptions options;
  DiscontinuityMesher mesher;
  std::unique_ptr<ReferenceIrradiance> reference;
  std::vector<SolvedFace> faces;
  std::map<std::pair<int, int>, std::size_t> faceIndex;  // (polygon, mesh face id) → faces
  double secondsBackprojection = 0.0;
  BackprojectionCounts counts;  // of the last build or update
  UpdateReport lastUpdate;

  Impl(const Scene& s, const FrameGeometry& f, MesherOptions o)
      : scene(s), frame(f), options(o), mesher(s, frame, meshOnly(o)),
        reference(std::make_unique<ReferenceIrradiance>(s, frame)) {
    mesher.build();
    const auto start = std::chrono::steady_clock::now();
    // Progress: the mesh is the first half of the work, the backprojections the second.
    std::size_t total = 0, done = 0;
    for (const ReceiverMesh& mesh : mesher.meshes()) total += mesh.faceCount();
    solveAll([&](std::size_t faceCount) {
      done += faceCount;
      if (options.progress &&
          !options.progress(0.5 + 0.5 * static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(1, total))))
        throw OperationCancelled("backprojections: cancelled");
    });
    if (options.progress && !options.progress(1.0)) throw OperationCancelled("backprojections: cancelled");
    secondsBackprojection = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// Seeding everywhere: asked for, or the faces are not complete.
  bool seedEveryFace() const {
    return options.backprojection == BackprojectionMethod::Seed || options.boundariesOnly;
  }

  BackprojectionPropagation propagation() const {
    return BackprojectionPropagation(scene, frame, mesher.topology(), *reference, mesher.surfaces(),
                                     options.backprojection == BackprojectionMethod::Propagate,
                                     options.backprojection == BackprojectionMethod::Reclip);
  }

  /// Which lights a receiver's faces need: unseen (proven: nothing of the
  /// light reaches it) or not asked for get an empty aspect, zero.
  std::vector<bool> lightsToSolve(int polygonId) const {
    std::vector<bool> solve(scene.lights.size());
    for (int l = 0; l < static_cast<int>(scene.lights.size()); ++l) {
      const ReceiverLighting lighting = mesher.analysis().lighting(l, polygonId);
      solve[l] = lighting != ReceiverLighting::NotAsked && lighting != ReceiverLighting::Unseen;
    }
    return solve;
  }

  /// Every face of every receiver from scratch (a full build).
  void solveAll(const std::function<void(std::size_t)>& meshDone) {
    faces.clear();
    counts = {};
    const BackprojectionPropagation solver = propagation();
    for (const ReceiverMesh& mesh : mesher.meshes()) {
      const std::vector<MeshFace> meshFaces = mesh.faces();
      const std::vector<bool> lights = lightsToSolve(mesh.polygonId());
      if (seedEveryFace()) {
        for (const MeshFace& face : meshFaces) faces.push_back(solver.seed(mesh, face, lights, counts));
      } else {
        std::vector<int> wanted;
        for (const MeshFace& face : meshFaces) wanted.push_back(face.faceId);
        for (SolvedFace& face : solver.propagate(mesh, meshFaces, wanted, [](int) { return nullptr; }, lights, counts))
          faces.push_back(std::move(face));
      }
      meshDone(meshFaces.size());
    }
    for (SolvedFace& face : faces) stamp(face);
    reindex();
    mesher.clearModifiedFaces();
  }

  /// A fresh serial for every face solved since the last stamp.
  static void stamp(SolvedFace& face) {
    static std::atomic<std::uint64_t> next{1};
    face.serial = next.fetch_add(1, std::memory_order_relaxed);
  }

  void reindex() {
    faceIndex.clear();
    for (std::size_t i = 0; i < faces.size(); ++i) faceIndex[{faces[i].polygonId, faces[i].faceId}] = i;
  }

  /// Whether a moved object's box (old or new pose) meets the shaft from the
  /// face's box to any light (the convex hull of both).
  bool shaftMeetsMovedObject(const Box3& faceBox, const UpdateReport& report) const {
    const double margin = 1e-7 * scene.size;
    for (const Light& light : scene.lights) {
      // The shaft: the hull of the light and the face's box.
      std::vector<Vec3> shaft = light.polygon;
      for (int c = 0; c < 8; ++c)
        shaft.push_back({c & 1 ? faceBox.hi.x : faceBox.lo.x, c & 2 ? faceBox.hi.y : faceBox.lo.y,
                         c & 4 ? faceBox.hi.z : faceBox.lo.z});
      for (const Box3& moved : report.movedBoxes)
        if (hullMayMeetBox(shaft, moved, margin)) return true;
    }
    return false;
  }

  /// After a mesh update: backprojections of the faces that are new or
  /// changed, or whose interior lies in a motion volume (their shaft may
  /// hold the moved object), rebuilt; every other face keeps its own.
  void updateFaces(const UpdateReport& report) {
    const auto start = std::chrono::steady_clock::now();
    std::set<int> receivers(report.editedReceivers.begin(), report.editedReceivers.end());
    for (const ModifiedRegion& region : report.modifiedRegions) receivers.insert(region.polygonId);
    const std::set<int> rebuilt(report.rebuiltReceivers.begin(), report.rebuiltReceivers.end());
    const double margin = 1e-7 * scene.size;
    std::vector<char> drop(faces.size(), 0);
    std::vector<SolvedFace> added;
    int reevaluated = 0;
    std::set<int> relit(report.editedReceivers.begin(), report.editedReceivers.end());
    counts = {};
    const BackprojectionPropagation solver = propagation();
    for (int r : receivers) {
      const ReceiverMesh& mesh = mesher.mesh(r);
      const std::vector<int> modifiedList = mesh.modifiedFaces();
      const std::set<int> modified(modifiedList.begin(), modifiedList.end());
      std::vector<int> alive;  // sorted below: a set's node per face cost more than the rest at 10k polygons
      alive.reserve(mesh.faceCount());
      std::vector<int> fresh;
      mesh.forEachFaceBounds([&](const ReceiverMesh::FaceBounds& face) {
        alive.push_back(face.faceId);
        const auto it = rebuilt.count(r) ? faceIndex.end() : faceIndex.find({r, face.faceId});
        bool isFresh = it == faceIndex.end() || modified.count(face.faceId);
        if (!isFresh) {
          // The whole face, not one point of it: a face partly inside a
          // volume may have changed there (its seed point may lie there).
          for (const MotionVolume& volume : report.motionVolumes)
            isFresh = isFresh || mayIntersect(volume, face.bounds, margin);
          // Inside a volume: changed only if a moved object (old or new
          // pose) enters the shaft between the face and a light.
          if (isFresh) isFresh = shaftMeetsMovedObject(face.bounds, report);
        }
        if (!isFresh) return;
        if (it != faceIndex.end()) drop[it->second] = 1;
        fresh.push_back(face.faceId);
      });
      std::sort(fresh.begin(), fresh.end());
      std::sort(alive.begin(), alive.end());
      if (!fresh.empty()) {
        // Boundaries and interior points (about as costly as a
        // triangulation) only where propagation reads them: the fresh faces
        // and their neighbours, not the thousands of a floor.
        std::set<int> pointed(fresh.begin(), fresh.end());
        const std::set<int> around = mesh.adjacentFaces(pointed);
        pointed.insert(around.begin(), around.end());
        const std::vector<MeshFace> meshFaces = mesh.faces(pointed, FaceDetail::WithInteriorPoint);
        const std::vector<bool> lights = lightsToSolve(r);
        if (seedEveryFace()) {
          const std::set<int> freshSet(fresh.begin(), fresh.end());
          for (const MeshFace& face : meshFaces)
            if (freshSet.count(face.faceId)) added.push_back(solver.seed(mesh, face, lights, counts));
        } else {
          // From the faces that keep theirs (valid in this frame).
          const auto known = [&](int faceId) -> const SolvedFace* {
            const auto it = faceIndex.find({r, faceId});
            return it == faceIndex.end() || drop[it->second] || rebuilt.count(r) ? nullptr : &faces[it->second];
          };
          for (SolvedFace& face : solver.propagate(mesh, meshFaces, fresh, known, lights, counts))
            added.push_back(std::move(face));
        }
        relit.insert(r);
        reevaluated += static_cast<int>(fresh.size());
      }
      // Faces gone from the mesh (merged, split, or the whole mesh rebuilt).
      for (auto it = faceIndex.lower_bound({r, std::numeric_limits<int>::min()});
           it != faceIndex.end() && it->first.first == r; ++it)
        if (rebuilt.count(r) || !std::binary_search(alive.begin(), alive.end(), it->first.second)) drop[it->second] = 1;
    }
    std::vector<SolvedFace> kept;
    kept.reserve(faces.size() + added.size());
    for (std::size_t i = 0; i < faces.size(); ++i)
      if (!drop[i]) kept.push_back(std::move(faces[i]));
    for (SolvedFace& face : added) {
      stamp(face);
      kept.push_back(std::move(face));
    }
    faces = std::move(kept);
    reindex();
    mesher.clearModifiedFaces();
    lastUpdate.relitReceivers.assign(relit.begin(), relit.end());
    lastUpdate.facesReevaluated = reevaluated;
    lastUpdate.facesTotal = static_cast<int>(faces.size());
    lastUpdate.secondsBackprojection = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// The face's backprojections rebuilt at p, or nothing where one does not
  /// rebuild validly (see evaluateAspectChecked).
  std::optional<double> evaluateChecked(const SolvedFace& face, const Vec3& p,
                                        AspectPoint where = AspectPoint::Interior) const {
    double total = 0.0;
    const Vec3& normal = frame.polygons[face.polygonId].normal;
    for (std::size_t l = 0; l < face.aspects.size(); ++l) {
      const auto value = evaluateAspectChecked(face.aspects[l], scene.lights[l], p, normal, where);
      if (!value) return std::nullopt;
      total += *value;
    }
    return total;
  }

  /// At a mesh vertex (or a point of a face's boundary): the face's value.
  /// Else, on a contact edge, the value a hair inside the face towards
  /// `inside` (the limit from its side: irradiance jumps there). Else the
  /// value of the other faces around the point where at least two of them
  /// rebuild there and agree (irradiance is continuous off contacts, so
  /// every face whose closure holds the point has its value). Else the exact
  /// reference at the point (counted). Off contacts no step inside is
  /// taken: under a hair-thin gap the light sees the point's neighbourhood
  /// magnified a millionfold, and a step of 1e-9 of the way inside changed
  /// a value by 1e-4.
  double evaluateAtCorner(const SolvedFace& face, const ExactPoint2& corner, const Vec3& inside) const {
    const ReceiverMesh& mesh = mesher.mesh(face.polygonId);
    const Vec3 p = toVec3(mesh.chart().lift(corner));
    if (const auto value = evaluateChecked(face, p, AspectPoint::Closure)) return *value;
    const PointNeighbourhood around = mesh.neighbourhood(corner);
    const auto& types = around.edgeTypes;
    if (std::binary_search(types.begin(), types.end(), EventType::Contact)) {
      if (const auto value = evaluateChecked(face, p + (inside - p) * 1e-9)) {
        ++nudgedCorners;
        return *value;
      }
    } else if (const auto value = agreedNeighbourValue(face, around.faceIds, p)) {
      ++neighbourCorners;
      return *value;
    }
    ++referenceCorners;
    return referenceIrradiance(p, face.polygonId);
  }

  /// The value at p of the faces `around` it other than `face`, where at
  /// least two rebuild there and all that do agree to 1e-12 of the
  /// unoccluded value.
  std::optional<double> agreedNeighbourValue(const SolvedFace& face, const std::vector<int>& around,
                                             const Vec3& p) const {
    std::vector<double> values;
    for (const int other : around) {
      const auto it = faceIndex.find({face.polygonId, other});
      if (other == face.faceId || it == faceIndex.end()) continue;
      if (const auto value = evaluateChecked(faces[it->second], p, AspectPoint::Closure)) values.push_back(*value);
    }
    if (values.size() < 2) return std::nullopt;
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    double unoccluded = 0.0;
    const Vec3& normal = frame.polygons[face.polygonId].normal;
    for (const Light& light : scene.lights) unoccluded += light.radiance * unoccludedPolygonFactor(p, normal, light.polygon);
    if (*high - *low > 1e-12 * unoccluded) return std::nullopt;
    return values.front();
  }

  double evaluate(const SolvedFace& face, const Vec3& p) const {
    if (const auto value = evaluateChecked(face, p)) return *value;
    ++referenceCorners;
    return referenceIrradiance(p, face.polygonId);
  }

  /// The reference at p from the lights asked for (MesherOptions::lights; all by default).
  double referenceIrradiance(const Vec3& p, int polygonId) const {
    if (options.lights.empty()) return reference->irradiance(p, polygonId);
    double total = 0.0;
    for (int l = 0; l < static_cast<int>(scene.lights.size()); ++l)
      if (mesher.analysis().lightAsked(l)) total += reference->visibleRegion(p, polygonId, l).irradiance;
    return total;
  }

  mutable int neighbourCorners = 0;
  mutable int nudgedCorners = 0;
  mutable int referenceCorners = 0;
};

ShadowSolution::ShadowSolution(const Scene& scene, const FrameGeometry& frame, MesherOptions options)
    : impl_(std::make_unique<Impl>(scene, frame, options)) {}
ShadowSolution::~ShadowSolution() = default;

const UpdateReport& ShadowSolution::update(const FrameGeometry& next) {
  Impl& s = *impl_;
  const auto start = std::chrono::steady_clock::now();
  s.lastUpdate = s.mesher.update(next);
  s.frame = next;
  s.reference = std::make_unique<ReferenceIrradiance>(s.scene, s.frame);
  if (s.lastUpdate.incremental) {
    s.updateFaces(s.lastUpdate);
  } else {
    s.solveAll([](std::size_t) {});
    s.lastUpdate.relitReceivers = s.lastUpdate.editedReceivers;
    s.lastUpdate.facesReevaluated = static_cast<int>(s.faces.size());
    s.lastUpdate.facesTotal = static_cast<int>(s.faces.size());
  }
  s.lastUpdate.secondsTotal = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s.lastUpdate;
}

const UpdateReport& ShadowSolution::lastUpdate() const { return impl_->lastUpdate; }
const FrameGeometry& ShadowSolution::frame() const { return impl_->frame; }

const DiscontinuityMesher& ShadowSolution::mesher() const { return impl_->mesher; }
const std::vector<SolvedFace>& ShadowSolution::faces() const { return impl_->faces; }

const SolvedFace* ShadowSolution::solvedFace(int polygonId, int faceId) const {
  const auto it = impl_->faceIndex.find({polygonId, faceId});
  return it == impl_->faceIndex.end() ? nullptr : &impl_->faces[it->second];
}
double ShadowSolution::secondsBackprojection() const { return impl_->secondsBackprojection; }
const BackprojectionCounts& ShadowSolution::backprojectionCounts() const { return impl_->counts; }

double ShadowSolution::faceIrradiance(const SolvedFace& face, const Vec3& p) const { return impl_->evaluate(face, p); }
double ShadowSolution::faceIrradiance(const SolvedFace& face, const ExactPoint2& corner, const Vec3& inside) const {
  return impl_->evaluateAtCorner(face, corner, inside);
}

double ShadowSolution::irradiance(const Vec3& p, int polygonId) const {
  const ReceiverMesh& mesh = impl_->mesher.mesh(polygonId);
  const int faceId = mesh.locateFace(mesh.chart().toChart(p));
  const auto it = impl_->faceIndex.find({polygonId, faceId});
  if (faceId < 0 || it == impl_->faceIndex.end()) return impl_->referenceIrradiance(p, polygonId);
  return impl_->evaluate(impl_->faces[it->second], p);
}

std::vector<LitTriangle> ShadowSolution::litTriangles() const {
  std::vector<LitTriangle> out;
  int frameFaceId = 0;
  for (const ReceiverMesh& mesh : impl_->mesher.meshes()) {
    std::map<int, int> frameIds;
    for (const MeshTriangle& t : triangulate(mesh)) {
      const auto it = impl_->faceIndex.find({mesh.polygonId(), t.faceId});
      if (it == impl_->faceIndex.end()) continue;
      if (!frameIds.count(t.faceId)) frameIds[t.faceId] = frameFaceId++;
      LitTriangle lit;
      lit.polygonId = mesh.polygonId();
      lit.frameFaceId = frameIds[t.faceId];
      const ExactPoint2* corners[3] = {&t.a, &t.b, &t.c};
      for (int k = 0; k < 3; ++k) lit.corners[k] = toVec3(mesh.chart().lift(*corners[k]));
      const Vec3 centroid = (lit.corners[0] + lit.corners[1] + lit.corners[2]) / 3.0;
      for (int k = 0; k < 3; ++k)
        lit.irradiance[k] = impl_->evaluateAtCorner(impl_->faces[it->second], *corners[k], centroid);
      out.push_back(lit);
    }
  }
  return out;
}

int ShadowSolution::neighbourCorners() const { return impl_->neighbourCorners; }
int ShadowSolution::nudgedCorners() const { return impl_->nudgedCorners; }
int ShadowSolution::referenceFallbacks() const { return impl_->referenceCorners; }

}  // namespace penumbra
