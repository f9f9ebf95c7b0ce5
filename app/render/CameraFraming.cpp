#include "CameraFraming.h"

#include <algorithm>
#include <cmath>

namespace penumbra::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 1.04;  // a little air around the data

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
  const double length = std::sqrt(dot(a, a));
  return {a[0] / length, a[1] / length, a[2] / length};
}
double radians(double degrees) { return degrees * kPi / 180.0; }

}  // namespace

Vec3 CameraPose::direction() const {
  return normalized({focalPoint[0] - position[0], focalPoint[1] - position[1],
                     focalPoint[2] - position[2]});
}

CameraPose frameCamera(View view, const Bounds& bounds, double aspect,
                       std::optional<double> azimuthDegrees,
                       std::optional<double> elevationDegrees) {
  const Vec3 centre{(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                    (bounds[4] + bounds[5]) / 2};
  const Vec3 extent{bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]};
  const double diagonal = std::max(std::sqrt(dot(extent, extent)), 1e-12);

  CameraPose pose;
  pose.focalPoint = centre;
  if (view == View::Top) {
    pose.parallel = true;
    pose.viewUp = {0, 1, 0};
    pose.position = {centre[0], centre[1], bounds[5] + diagonal};
    const double halfWidth = std::max(extent[0], 1e-12) / 2;
    const double halfHeight = std::max(extent[1], 1e-12) / 2;
    pose.parallelScale = kMargin * std::max(halfHeight, halfWidth / aspect);
    return pose;
  }

  const double azimuth = radians(azimuthDegrees.value_or(view == View::Front ? 270.0 : 225.0));
  const double elevation = radians(elevationDegrees.value_or(view == View::Front ? 0.0 : 60.0));
  // From the centre towards the camera.
  const Vec3 towardsCamera{std::cos(elevation) * std::cos(azimuth),
                           std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
  const Vec3 forward{-towardsCamera[0], -towardsCamera[1], -towardsCamera[2]};
  // Looking (nearly) straight up or down: +y is up in the picture instead of +z.
  const Vec3 upHint = std::abs(towardsCamera[2]) > 0.999 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  const Vec3 right = normalized(cross(forward, upHint));
  pose.viewUp = cross(right, forward);

  const double tanHalfHeight = std::tan(radians(pose.viewAngle) / 2);
  const double tanHalfWidth = tanHalfHeight * aspect;
  // The camera stands at distance d from the centre; a corner at offset q is
  // at depth d - q.towardsCamera and must satisfy |q.right| <= tanHalfWidth *
  // depth and |q.up| <= tanHalfHeight * depth.
  double distance = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 q{bounds[(corner & 1) ? 1 : 0] - centre[0], bounds[(corner & 2) ? 3 : 2] - centre[1],
                 bounds[(corner & 4) ? 5 : 4] - centre[2]};
    const double depthOffset = dot(q, towardsCamera);
    distance = std::max({distance, depthOffset + std::abs(dot(q, right)) / tanHalfWidth,
                         depthOffset + std::abs(dot(q, pose.viewUp)) / tanHalfHeight});
  }
  distance = std::max(distance * kMargin, 1e-3 * diagonal);
  pose.position = {centre[0] + distance * towardsCamera[0], centre[1] + distance * towardsCamera[1],
                   centre[2] + distance * towardsCamera[2]};
  return pose;
}

}  // namespace penumbra::render
