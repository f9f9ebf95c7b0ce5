#include "meshing/ShadowSolution.h"

#include <chrono>
#include <map>
#include <optional>

#include "irradiance/AspectEvaluation.h"

namespace penumbra {

struct ShadowSolution::Impl {
  const Scene& scene;
  FrameGeometry frame;
  DiscontinuityMesher mesher;
  ReferenceIrradiance reference;
  std::vector<SolvedFace> faces;
  std::map<std::pair<int, int>, std::size_t> faceIndex;  // (polygon, mesh face id) → faces
  double secondsBackprojection = 0.0;

  Impl(const Scene& s, const FrameGeometry& f, MesherOptions options)
      : scene(s), frame(f), mesher(s, frame, options), reference(s, frame), options(options) {
    mesher.build();
    const auto start = std::chrono::steady_clock::now();
    for (const ReceiverMesh& mesh : mesher.meshes()) {
      for (const MeshFace& face : mesh.faces()) {
        SolvedFace solved;
        solved.polygonId = mesh.polygonId();
        solved.faceId = face.faceId;
        const Vec3 seed = toVec3(mesh.chart().lift(face.interiorPoint));
        for (int l = 0; l < static_cast<int>(scene.lights.size()); ++l)
          solved.aspects.push_back(reference.visibleRegion(seed, mesh.polygonId(), l));
        faceIndex[{solved.polygonId, solved.faceId}] = faces.size();
        faces.push_back(std::move(solved));
      }
    }
    secondsBackprojection = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// The face's backprojections rebuilt at p, or nothing where one does not
  /// rebuild validly (see evaluateAspectChecked).
  std::optional<double> evaluateChecked(const SolvedFace& face, const Vec3& p) const {
    double total = 0.0;
    const Vec3& normal = frame.polygons[face.polygonId].normal;
    for (std::size_t l = 0; l < face.aspects.size(); ++l) {
      const auto value = evaluateAspectChecked(face.aspects[l], scene.lights[l], p, normal);
      if (!value) return std::nullopt;
      total += *value;
    }
    return total;
  }

  /// At a mesh vertex: the face's value, else the value a hair inside the
  /// face towards `inside` (a singular corner of a contact), else the exact
  /// reference at the vertex (counted: it means the face is incomplete there).
  double evaluateAtCorner(const SolvedFace& face, const Vec3& p, const Vec3& inside) const {
    if (const auto value = evaluateChecked(face, p)) return *value;
    if (const auto value = evaluateChecked(face, p + (inside - p) * 1e-9)) {
      ++nudgedCorners;
      return *value;
    }
    ++referenceCorners;
    return reference.irradiance(p, face.polygonId);
  }

  double evaluate(const SolvedFace& face, const Vec3& p) const {
    if (const auto value = evaluateChecked(face, p)) return *value;
    ++referenceCorners;
    return reference.irradiance(p, face.polygonId);
  }

  MesherOptions options;
  UpdateReport lastUpdate;
  mutable int nudgedCorners = 0;
  mutable int referenceCorners = 0;
};

ShadowSolution::ShadowSolution(const Scene& scene, const FrameGeometry& frame, MesherOptions options)
    : impl_(std::make_unique<Impl>(scene, frame, options)) {}
ShadowSolution::~ShadowSolution() = default;

const UpdateReport& ShadowSolution::update(const FrameGeometry& next) {
  // Interim: recompute from scratch (the incremental path is being written).
  const auto start = std::chrono::steady_clock::now();
  const MesherOptions options = impl_->options;
  const Scene& scene = impl_->scene;
  impl_ = std::make_unique<Impl>(scene, next, options);
  impl_->lastUpdate.incremental = false;
  impl_->lastUpdate.reason = "incremental update not written yet: recomputed from scratch";
  impl_->lastUpdate.secondsTotal = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return impl_->lastUpdate;
}

const UpdateReport& ShadowSolution::lastUpdate() const { return impl_->lastUpdate; }
const FrameGeometry& ShadowSolution::frame() const { return impl_->frame; }

const DiscontinuityMesher& ShadowSolution::mesher() const { return impl_->mesher; }
const std::vector<SolvedFace>& ShadowSolution::faces() const { return impl_->faces; }
double ShadowSolution::secondsBackprojection() const { return impl_->secondsBackprojection; }

double ShadowSolution::faceIrradiance(const SolvedFace& face, const Vec3& p) const { return impl_->evaluate(face, p); }

double ShadowSolution::irradiance(const Vec3& p, int polygonId) const {
  const ReceiverMesh& mesh = impl_->mesher.mesh(polygonId);
  const int faceId = mesh.locateFace(mesh.chart().toChart(p));
  const auto it = impl_->faceIndex.find({polygonId, faceId});
  if (faceId < 0 || it == impl_->faceIndex.end()) return impl_->reference.irradiance(p, polygonId);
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
        lit.irradiance[k] = impl_->evaluateAtCorner(impl_->faces[it->second], lit.corners[k], centroid);
      out.push_back(lit);
    }
  }
  return out;
}

int ShadowSolution::nudgedCorners() const { return impl_->nudgedCorners; }
int ShadowSolution::referenceFallbacks() const { return impl_->referenceCorners; }

}  // namespace penumbra
