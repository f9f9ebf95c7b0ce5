#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scene/PolygonPlane.h"

namespace penumbra {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Matrix3 {
  double m[3][3];
  Vec3 operator*(const Vec3& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
};

// Quarter turns get exact sines and cosines, so that an axis-aligned object
// turned by 90° stays exactly axis-aligned.
void sinCosDegrees(double degrees, double& s, double& c) {
  double r = std::fmod(degrees, 360.0);
  if (r < 0) r += 360.0;
  if (r == 0.0) { s = 0; c = 1; }
  else if (r == 90.0) { s = 1; c = 0; }
  else if (r == 180.0) { s = 0; c = -1; }
  else if (r == 270.0) { s = -1; c = 0; }
  else { s = std::sin(r * kPi / 180.0); c = std::cos(r * kPi / 180.0); }
}

// Rodrigues: R = cI + s[k]x + (1-c)kkᵀ for the unit axis k.
Matrix3 rotationMatrix(const Vec3& axis, double degrees) {
  const Vec3 k = normalized(axis);
  double s, c;
  sinCosDegrees(degrees, s, c);
  const double t = 1.0 - c;
  return {{{c + t * k.x * k.x, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y},
           {t * k.y * k.x + s * k.z, c + t * k.y * k.y, t * k.y * k.z - s * k.x},
           {t * k.z * k.x - s * k.y, t * k.z * k.y + s * k.x, c + t * k.z * k.z}}};
}

std::vector<Vec3> flatten(const std::vector<std::vector<Vec3>>& polygons) {
  std::size_t count = 0;
  for (const auto& polygon : polygons) count += polygon.size();
  std::vector<Vec3> points;
  points.reserve(count);
  for (const auto& polygon : polygons) points.insert(points.end(), polygon.begin(), polygon.end());
  return points;
}

std::vector<std::vector<Vec3>> unflatten(const std::vector<Vec3>& points,
                                         const std::vector<std::vector<Vec3>>& shape) {
  std::vector<std::vector<Vec3>> polygons;
  polygons.reserve(shape.size());
  auto it = points.begin();
  for (const auto& polygon : shape) {
    polygons.emplace_back(it, it + static_cast<std::ptrdiff_t>(polygon.size()));
    it += static_cast<std::ptrdiff_t>(polygon.size());
  }
  return polygons;
}

}  // namespace

bool RigidScaleTransform::isIdentity() const {
  return scale == Vec3(1, 1, 1) && std::fmod(rotationDegrees, 360.0) == 0.0 &&
         translate == Vec3(0, 0, 0);
}

std::vector<Vec3> RigidScaleTransform::apply(const std::vector<Vec3>& points) const {
  if (points.empty() || isIdentity()) return points;
  Box3 box;
  for (const Vec3& p : points) box.add(p);
  const Vec3 scalePivot = pivot.value_or(box.center());
  const Vec3 turnPivot = rotationPivot.value_or(scalePivot);
  // Identity steps are skipped, not computed: (p - c) * 1 + c need not be p.
  const bool scaleAxis[3] = {scale.x != 1.0, scale.y != 1.0, scale.z != 1.0};
  const bool turning = std::fmod(rotationDegrees, 360.0) != 0.0;
  const Matrix3 rotation = turning ? rotationMatrix(rotationAxis, rotationDegrees) : Matrix3{};
  std::vector<Vec3> result;
  result.reserve(points.size());
  for (Vec3 p : points) {
    for (int i = 0; i < 3; ++i)
      if (scaleAxis[i]) p[i] = scalePivot[i] + (p[i] - scalePivot[i]) * scale[i];
    if (turning) p = turnPivot + rotation * (p - turnPivot);
    p += translate;
    result.push_back(p);
  }
  return result;
}

std::vector<std::vector<Vec3>> SceneObject::placedPolygons(int k) const {
  const bool posed = dynamic && !poses.empty();
  if (transform.isIdentity() && (!posed || poses[std::min<std::size_t>(k, poses.size() - 1)].isIdentity()))
    return polygons;
  // All polygons move at once: the default pivot is the whole object's.
  std::vector<Vec3> points = transform.apply(flatten(polygons));
  if (posed) points = poses[std::min<std::size_t>(k, poses.size() - 1)].apply(points);
  return unflatten(points, polygons);
}

int Scene::polygonCount() const {
  int count = 0;
  for (const SceneObject& object : objects) count += static_cast<int>(object.polygons.size());
  return count;
}

int Scene::frameCount() const {
  std::size_t frames = 1;
  for (const SceneObject& object : objects)
    if (object.dynamic) frames = std::max(frames, object.poses.size());
  return static_cast<int>(frames);
}

Scene Scene::heldAt(int k) const {
  const FrameGeometry posed = frame(k);
  Scene held = *this;
  for (SceneObject& object : held.objects) {
    object.transform = RigidScaleTransform{};
    object.dynamic = false;
    object.poses.clear();
  }
  for (const ScenePolygon& polygon : posed.polygons)
    held.objects[polygon.objectIndex].polygons[polygon.indexInObject] = polygon.vertices;
  return held;
}

FrameGeometry Scene::frame(int k) const {
  if (k < 0) throw std::out_of_range("Scene::frame: negative frame " + std::to_string(k));
  FrameGeometry geometry;
  geometry.frame = k;
  geometry.polygons.reserve(static_cast<std::size_t>(polygonCount()));
  // Ids are counted here rather than read from firstPolygonId, so that
  // polygons[id].id == id holds for any scene, loaded or built by hand.
  int nextId = 0;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const SceneObject& object = objects[o];
    std::vector<std::vector<Vec3>> placed = object.placedPolygons(k);
    for (std::size_t i = 0; i < placed.size(); ++i) {
      ScenePolygon polygon;
      polygon.id = nextId++;
      polygon.objectIndex = static_cast<int>(o);
      polygon.indexInObject = static_cast<int>(i);
      const PolygonPlane plane = polygonPlane(placed[i]);
      polygon.vertices = projectOntoPlane(placed[i], plane);
      polygon.normal = plane.normal;
      polygon.centroid = plane.centroid;
      for (const Vec3& v : polygon.vertices) polygon.bounds.add(v);
      geometry.polygons.push_back(std::move(polygon));
    }
  }
  return geometry;
}

double Scene::computeSize() const {
  Box3 box;
  auto addAll = [&box](const std::vector<Vec3>& points) {
    for (const Vec3& p : points) box.add(p);
  };
  for (const Light& light : lights) addAll(light.polygon);
  for (const SceneObject& object : objects) {
    const std::vector<Vec3> placed = object.transform.apply(flatten(object.polygons));
    // Frames past an object's last pose repeat it: its poses are all it takes.
    if (object.dynamic && !object.poses.empty())
      for (const RigidScaleTransform& pose : object.poses) addAll(pose.apply(placed));
    else
      addAll(placed);
  }
  return box.diagonal();
}

}  // namespace penumbra
