#pragma once
// The scene model of the interchange contract (shared/scene-format.md §1):
// lights, objects with their polygons, the static transform and per-frame
// poses. A Scene is what a file says; a FrameGeometry is the world-space
// geometry of one frame, the input of every lighting computation.

#include <optional>
#include <string>
#include <vector>

#include "geometry/Vec3.h"

namespace penumbra {

/// Scale about the pivot, rotate about the pivot, translate (contract order).
struct RigidScaleTransform {
  Vec3 scale{1.0, 1.0, 1.0};
  Vec3 rotationAxis{0.0, 0.0, 1.0};
  double rotationDegrees = 0.0;
  Vec3 translate{0.0, 0.0, 0.0};
  /// Pivot for scale and rotation; when absent, the centre of the bounding box
  /// of the geometry the transform is applied to.
  std::optional<Vec3> pivot;
  /// A pivot given inside `rotate`: applies to the rotation only, wins there.
  std::optional<Vec3> rotationPivot;

  bool isIdentity() const;
  /// Applies the transform to `points`, resolving the default pivot from them.
  std::vector<Vec3> apply(const std::vector<Vec3>& points) const;
};

struct Light {
  std::string name;
  std::vector<Vec3> polygon;  ///< convex, counter-clockwise seen from the lit side
  double radiance = 0.0;      ///< W·sr⁻¹·m⁻² (or cd·m⁻² giving lux)
};

struct SceneObject {
  std::string name;
  /// Polygons in the object's own coordinates (before `transform`).
  std::vector<std::vector<Vec3>> polygons;
  std::string meshPath;  ///< as written in the file (empty for inline polygons)
  RigidScaleTransform transform;
  bool dynamic = false;
  std::vector<RigidScaleTransform> poses;  ///< one per frame (dynamic only)
  int firstPolygonId = 0;                 ///< PolygonId of polygons[0]

  /// The polygons after `transform` and, for a dynamic object, pose
  /// min(k, poses-1); not yet projected onto their planes.
  std::vector<std::vector<Vec3>> placedPolygons(int k) const;
};

/// One polygon of one frame in world coordinates, projected onto its plane.
struct ScenePolygon {
  int id = 0;            ///< PolygonId (contract numbering)
  int objectIndex = 0;   ///< index into Scene::objects
  int indexInObject = 0; ///< index within its object
  std::vector<Vec3> vertices;
  Vec3 normal;           ///< unit Newell normal (front side)
  Vec3 centroid;         ///< mean of the vertices; the plane passes through it
  Box3 bounds;
};

struct FrameGeometry {
  int frame = 0;
  std::vector<ScenePolygon> polygons;  ///< indexed by PolygonId
};

struct Scene {
  std::string filePath;  ///< the scene file as given
  std::string name;
  std::string description;
  std::vector<Light> lights;
  std::vector<SceneObject> objects;
  /// Diagonal of the bounding box of all polygons and lights over all frames.
  double size = 0.0;

  int polygonCount() const;
  /// 1 for a scene without dynamic objects, else the longest pose list.
  int frameCount() const;
  /// World geometry of frame k (dynamic objects at pose min(k, poses-1)).
  /// Throws std::out_of_range for k < 0.
  FrameGeometry frame(int k) const;
  /// This scene with every object held at its pose of frame k: one static
  /// frame, no dynamic objects (what a frame needs when nothing will move).
  Scene heldAt(int k) const;
  /// The contract's scene size, computed from the geometry (the loader
  /// stores it in `size`).
  double computeSize() const;
};

}  // namespace penumbra
