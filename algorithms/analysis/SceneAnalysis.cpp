#include "analysis/SceneAnalysis.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <sstream>

#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"
#include "geometry/PolygonTriangulation.h"
#include "meshing/MotionVolumeBuilder.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

using FilteredPoint = FilteredKernel::Point_3;

FilteredPoint filtered(const Vec3& p) { return {p.x, p.y, p.z}; }

struct Triangle {
  std::array<Vec3, 3> corners;
  Box3 box;
};

std::vector<Triangle> trianglesOf(const ScenePolygon& polygon) {
  std::vector<Triangle> out;
  for (const auto& t : triangulatePolygon(polygon.vertices, polygon.normal)) {
    Triangle triangle{{polygon.vertices[t[0]], polygon.vertices[t[1]], polygon.vertices[t[2]]}, {}};
    for (const Vec3& c : triangle.corners) triangle.box.add(c);
    out.push_back(triangle);
  }
  return out;
}

/// Signs of an exact plane function at points: (any positive, any zero).
struct Signs {
  bool positive = false, zero = false, negative = false;
};

Signs signsOf(const ExactAffine& f, const std::vector<Vec3>& points) {
  Signs s;
  for (const Vec3& p : points) {
    const CGAL::Sign sign = CGAL::sign(f(toExact(p)));
    s.positive = s.positive || sign == CGAL::POSITIVE;
    s.zero = s.zero || sign == CGAL::ZERO;
    s.negative = s.negative || sign == CGAL::NEGATIVE;
  }
  return s;
}

Signs signsAbout(const Triangle& t, const std::vector<Vec3>& points) {
  Signs s;
  const FilteredPoint a = filtered(t.corners[0]), b = filtered(t.corners[1]), c = filtered(t.corners[2]);
  for (const Vec3& p : points) {
    const CGAL::Orientation o = CGAL::orientation(a, b, c, filtered(p));
    s.positive = s.positive || o == CGAL::POSITIVE;
    s.zero = s.zero || o == CGAL::COPLANAR;
    s.negative = s.negative || o == CGAL::NEGATIVE;
  }
  return s;
}

/// The shaft between one receiver and one light: what can cut a segment from
/// a point of the receiver to a point of the light.
struct Shaft {
  const std::vector<Vec3>& receiver;
  const std::vector<Vec3>& light;
  std::vector<Vec3> points;  // both
  Box3 box;
  std::shared_ptr<const MotionVolume> hull;
  double margin;
  /// The receiver's plane (its chart: the plane its horizon events and the
  /// reference's horizon clipping use).
  const ExactAffine* receiverPlane = nullptr;

  /// `known`: the hull of receiver and light from an earlier frame, if any.
  Shaft(const std::vector<Vec3>& r, const std::vector<Vec3>& l, double margin_, const ExactAffine* exactPlane,
        std::shared_ptr<const MotionVolume> known = nullptr)
      : receiver(r), light(l), margin(margin_), receiverPlane(exactPlane) {
    points = receiver;
    points.insert(points.end(), light.begin(), light.end());
    for (const Vec3& p : points) box.add(p);
    hull = known ? std::move(known) : std::make_shared<const MotionVolume>(convexHullVolume(points));
  }

  /// False only when the triangle provably meets no open segment receiver–light
  /// (the triangle wholly behind the light is the caller's test).
  bool mayBlock(const Triangle& t) const {
    if (!t.box.overlaps(box)) return false;
    const Signs r = signsAbout(t, receiver), l = signsAbout(t, light);
    const bool oneSide = !((r.positive || l.positive) && (r.negative || l.negative));
    // Weakly on one side: a segment meets the plane inside only when both ends lie on it.
    if (oneSide && !(r.zero && l.zero)) return false;
    // Wholly on or behind the receiver's plane: a segment from the receiver to
    // a light point in front of it runs in front (points behind give nothing),
    // and no edge of the triangle pierces the plane (no horizon event).
    if (receiverPlane && !signsOf(*receiverPlane, {t.corners.begin(), t.corners.end()}).positive) return false;
    return mayIntersect(*hull, t.box, margin);
  }
};

}  // namespace

const char* toString(ReceiverLighting lighting) {
  switch (lighting) {
    case ReceiverLighting::NotAsked: return "not asked";
    case ReceiverLighting::Unseen: return "unseen";
    case ReceiverLighting::Unoccluded: return "unoccluded";
    case ReceiverLighting::Shadowed: return "shadowed";
  }
  return "?";
}

SceneAnalysis::SceneAnalysis(const Scene& scene, const FrameGeometry& frame, const SceneAnalysisRequest& request)
    : SceneAnalysis(scene, frame, request, nullptr, nullptr) {}

SceneAnalysis::SceneAnalysis(const Scene& scene, const FrameGeometry& frame, const SceneAnalysisRequest& request,
                             const SceneAnalysis& previous, const FrameGeometry& previousFrame)
    : SceneAnalysis(scene, frame, request, &previous, &previousFrame) {}

SceneAnalysis::SceneAnalysis(const Scene& scene, const FrameGeometry& frame, const SceneAnalysisRequest& request,
                             const SceneAnalysis* previous, const FrameGeometry* previousFrame) {
  const auto start = std::chrono::steady_clock::now();
  analysed_ = true;
  const int lightCount = static_cast<int>(scene.lights.size());
  const int polygonCount = static_cast<int>(frame.polygons.size());
  lightAsked_.assign(lightCount, request.lights.empty());
  for (int l : request.lights)
    if (l >= 0 && l < lightCount) lightAsked_[l] = 1;
  receiverAsked_.assign(polygonCount, request.receivers.empty());
  for (int r : request.receivers)
    if (r >= 0 && r < polygonCount) receiverAsked_[r] = 1;
  silentTested_ = request.silentOccluders;
  lighting_.assign(lightCount, std::vector<ReceiverLighting>(polygonCount, ReceiverLighting::NotAsked));
  casts_.assign(lightCount, std::vector<char>(polygonCount, silentTested_ ? 0 : 1));
  counts_.assign(lightCount, {});
  shaftHulls_.assign(silentTested_ ? 0 : lightCount, std::vector<std::shared_ptr<const MotionVolume>>(polygonCount));

  // A receiver's lighting depends on the polygons in the box of it and the
  // light only; with every polygon casting (no silent-occluder test, whose
  // answers depend on all receivers at once) the previous frame's answer
  // stands for a static receiver whose box no moved polygon enters or leaves.
  const bool reuse = previous && previousFrame && previous->analysed_ && !silentTested_ && !previous->silentTested_ &&
                     previous->lightAsked_ == lightAsked_ && previous->receiverAsked_ == receiverAsked_ &&
                     previousFrame->polygons.size() == frame.polygons.size();
  std::vector<Box3> movedBoxes;  // old and new bounds of each moved polygon
  std::vector<char> moved(polygonCount, 0);
  if (reuse)
    for (const ScenePolygon& polygon : frame.polygons)
      if (polygon.vertices != previousFrame->polygons[polygon.id].vertices) {
        moved[polygon.id] = 1;
        movedBoxes.push_back(previousFrame->polygons[polygon.id].bounds);
        movedBoxes.push_back(polygon.bounds);
      }

  std::vector<std::optional<std::vector<Triangle>>> triangles(polygonCount);
  auto trianglesOfPolygon = [&](int id) -> const std::vector<Triangle>& {
    if (!triangles[id]) triangles[id] = trianglesOf(frame.polygons[id]);
    return *triangles[id];
  };
  std::vector<std::optional<ExactAffine>> receiverPlanes(polygonCount);
  auto receiverPlane = [&](int id) -> const ExactAffine& {
    if (!receiverPlanes[id]) receiverPlanes[id] = PlaneChart(frame.polygons[id].normal, frame.polygons[id].centroid).plane();
    return *receiverPlanes[id];
  };
  const double margin = 1e-7 * scene.size;
  for (int l = 0; l < lightCount; ++l) {
    if (!lightAsked_[l]) continue;
    const std::vector<Vec3>& light = scene.lights[l].polygon;
    const PolygonPlane plane = polygonPlane(light);
    const ExactAffine lightPlane = PlaneChart(plane.normal, plane.centroid).plane();
    LightAnalysisCounts& counts = counts_[l];
    std::vector<char> behind(polygonCount, 0);
    for (const ScenePolygon& polygon : frame.polygons) {
      behind[polygon.id] = !signsOf(lightPlane, polygon.vertices).positive;
      counts.polygonsBehindLight += behind[polygon.id];
    }
    Box3 lightBox;
    for (const Vec3& v : light) lightBox.add(v);
    for (const ScenePolygon& receiver : frame.polygons) {
      if (!receiverAsked_[receiver.id]) continue;
      ReceiverLighting& status = lighting_[l][receiver.id];
      const bool mayReuse = reuse && !moved[receiver.id];
      if (mayReuse) {
        // Unseen depends on the receiver and the light alone.
        status = previous->lighting_[l][receiver.id];
        Box3 box = lightBox;
        box.add(receiver.bounds);
        if (status == ReceiverLighting::Unseen ||
            std::none_of(movedBoxes.begin(), movedBoxes.end(), [&](const Box3& b) { return b.overlaps(box); })) {
          if (!shaftHulls_.empty()) shaftHulls_[l][receiver.id] = previous->shaftHulls_[l][receiver.id];
          continue;
        }
      }
      bool lightBehindReceiver = !signsOf(receiverPlane(receiver.id), light).positive;
      for (const Triangle& t : trianglesOfPolygon(receiver.id))
        lightBehindReceiver = lightBehindReceiver && !signsAbout(t, light).positive;
      if (behind[receiver.id] || lightBehindReceiver) {
        status = ReceiverLighting::Unseen;
        continue;
      }
      status = ReceiverLighting::Unoccluded;
      const Shaft shaft(receiver.vertices, light, margin, &receiverPlane(receiver.id),
                        mayReuse ? previous->shaftHulls_[l][receiver.id] : nullptr);
      if (!shaftHulls_.empty()) shaftHulls_[l][receiver.id] = shaft.hull;  // for the next frame's analysis
      // A moved polygon's triangles lie in its boxes: boxes the shaft's hull
      // test clears (at both poses) leave each of them cleared.
      if (mayReuse && std::none_of(movedBoxes.begin(), movedBoxes.end(), [&](const Box3& b) {
            return b.overlaps(shaft.box) && mayIntersect(*shaft.hull, b, margin);
          })) {
        status = previous->lighting_[l][receiver.id];
        continue;
      }
      for (const ScenePolygon& occluder : frame.polygons) {
        if (occluder.id == receiver.id || behind[occluder.id]) continue;
        if (status == ReceiverLighting::Shadowed && casts_[l][occluder.id]) continue;  // nothing new to learn
        if (!occluder.bounds.overlaps(shaft.box)) continue;
        const std::vector<Triangle>& occluderTriangles = trianglesOfPolygon(occluder.id);
        const bool blocks = std::any_of(occluderTriangles.begin(), occluderTriangles.end(),
                                        [&](const Triangle& t) { return shaft.mayBlock(t); });
        if (!blocks) continue;
        status = ReceiverLighting::Shadowed;
        casts_[l][occluder.id] = 1;
      }
    }
    for (const ScenePolygon& receiver : frame.polygons) {
      switch (lighting_[l][receiver.id]) {
        case ReceiverLighting::Unseen: ++counts.unseenReceivers; break;
        case ReceiverLighting::Unoccluded: ++counts.unoccludedReceivers; break;
        case ReceiverLighting::Shadowed: ++counts.shadowedReceivers; break;
        case ReceiverLighting::NotAsked: break;
      }
    }
    for (int p = 0; p < polygonCount; ++p) {
      if (behind[p]) continue;
      ++(casts_[l][p] ? counts.castingPolygons : counts.silentPolygons);
    }
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SceneAnalysis SceneAnalysis::withoutSkips(const Scene& scene, const FrameGeometry& frame,
                                          const SceneAnalysisRequest& request) {
  SceneAnalysis a;
  a.analysed_ = true;
  const int lightCount = static_cast<int>(scene.lights.size());
  const int polygonCount = static_cast<int>(frame.polygons.size());
  a.lightAsked_.assign(lightCount, request.lights.empty());
  for (int l : request.lights)
    if (l >= 0 && l < lightCount) a.lightAsked_[l] = 1;
  a.receiverAsked_.assign(polygonCount, request.receivers.empty());
  for (int r : request.receivers)
    if (r >= 0 && r < polygonCount) a.receiverAsked_[r] = 1;
  a.lighting_.assign(lightCount, std::vector<ReceiverLighting>(polygonCount, ReceiverLighting::NotAsked));
  a.casts_.assign(lightCount, std::vector<char>(polygonCount, 1));
  a.counts_.assign(lightCount, {});
  for (int l = 0; l < lightCount; ++l)
    for (int r = 0; r < polygonCount; ++r)
      if (a.lightAsked_[l] && a.receiverAsked_[r]) {
        a.lighting_[l][r] = ReceiverLighting::Shadowed;
        ++a.counts_[l].shadowedReceivers;
      }
  for (int l = 0; l < lightCount; ++l) a.counts_[l].castingPolygons = a.lightAsked_[l] ? polygonCount : 0;
  return a;
}

bool SceneAnalysis::lightAsked(int light) const { return !analysed_ || lightAsked_.at(light); }

bool SceneAnalysis::receiverAsked(int polygonId) const { return !analysed_ || receiverAsked_.at(polygonId); }

ReceiverLighting SceneAnalysis::lighting(int light, int polygonId) const {
  return analysed_ ? lighting_.at(light).at(polygonId) : ReceiverLighting::Shadowed;
}

bool SceneAnalysis::seenByAnyLight(int polygonId) const {
  if (!analysed_) return true;
  for (const auto& perLight : lighting_) {
    const ReceiverLighting s = perLight.at(polygonId);
    if (s == ReceiverLighting::Unoccluded || s == ReceiverLighting::Shadowed) return true;
  }
  return false;
}

bool SceneAnalysis::casts(int light, int polygonId) const {
  return !analysed_ || (lightAsked_.at(light) && casts_.at(light).at(polygonId));
}

int SceneAnalysis::receiversAsked() const {
  return static_cast<int>(std::count(receiverAsked_.begin(), receiverAsked_.end(), 1));
}

std::string SceneAnalysis::summary() const {
  std::ostringstream out;
  if (!analysed_) return "scene analysis off: every light, every receiver, every polygon casting\n";
  out << "receivers asked: " << receiversAsked() << " of " << receiverAsked_.size() << "\n";
  for (int l = 0; l < lightCount(); ++l) {
    out << "light " << l << ": ";
    if (!lightAsked_[l]) {
      out << "not asked (not computed)\n";
      continue;
    }
    const LightAnalysisCounts& c = counts_[l];
    out << c.unseenReceivers << " receivers unseen (zero, no surfaces), " << c.unoccludedReceivers
        << " unoccluded (analytic value, no shadow work), " << c.shadowedReceivers << " shadowed; "
        << c.polygonsBehindLight << " polygons behind the light, ";
    if (silentTested_) out << c.silentPolygons << " shadow no asked-for receiver (cast nothing)\n";
    else out << "every polygon casts (receivers may move: incremental structures kept)\n";
  }
  return out.str();
}

}  // namespace penumbra
