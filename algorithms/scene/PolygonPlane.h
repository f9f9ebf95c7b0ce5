#pragma once
// The plane of a scene polygon as the contract defines it (§1): Newell's
// normal through the centroid of the vertices. Loading, validation and
// Scene::frame all use these functions, so they agree on every polygon.

#include <vector>

#include "geometry/Kernel.h"
#include "geometry/Vec3.h"
#include "scene/Scene.h"

namespace penumbra {

struct PolygonPlane {
  Vec3 normal;      ///< unit Newell normal; zero for a polygon without area
  Vec3 centroid;    ///< mean of the vertices
  double area = 0;  ///< half the length of the Newell vector
};

PolygonPlane polygonPlane(const std::vector<Vec3>& polygon);

/// Signed distance of `p` from the plane (positive on the front side).
inline double signedPlaneDistance(const Vec3& p, const PolygonPlane& plane) {
  return dot(p - plane.centroid, plane.normal);
}

/// The largest distance of a vertex from the plane, and which vertex.
struct PlaneDeviation {
  double distance = 0;
  int vertex = -1;
};
PlaneDeviation planeDeviation(const std::vector<Vec3>& polygon, const PolygonPlane& plane);

/// Projects the vertices onto the plane, except when they already lie on it
/// to rounding precision: moving them then only adds rounding noise and would
/// part vertices that adjacent polygons share exactly.
std::vector<Vec3> projectOntoPlane(const std::vector<Vec3>& polygon, const PolygonPlane& plane);

/// The axis of the largest normal component: dropping it keeps a planar
/// polygon's 2D image faithful (an affine bijection of the plane).
int dominantAxis(const Vec3& normal);

/// `p` without coordinate `axis`, the other two in cyclic order, so a polygon
/// counter-clockwise about `normal` stays counter-clockwise when
/// normal[axis] > 0.
FilteredKernel::Point_2 dropAxis(const Vec3& p, int axis);
std::vector<FilteredKernel::Point_2> dropAxis(const std::vector<Vec3>& polygon, int axis);

/// A ScenePolygon with the contract's plane (as Scene::frame makes it, minus
/// the projection): for code and tests that build frames by hand.
ScenePolygon makeScenePolygon(int id, std::vector<Vec3> vertices, int objectIndex = 0, int indexInObject = 0);

}  // namespace penumbra
