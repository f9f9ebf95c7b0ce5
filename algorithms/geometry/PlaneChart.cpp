#include "geometry/PlaneChart.h"

#include "scene/PolygonPlane.h"

namespace penumbra {

ExactAffine planeThrough(const Vec3& normal, const Vec3& point) {
  const ExactFT a = normal.x, b = normal.y, c = normal.z;
  return {a, b, c, -(a * point.x + b * point.y + c * point.z)};
}

ExactPoint3 lerp(const ExactPoint3& a, const ExactPoint3& b, const ExactFT& t) {
  return ExactPoint3(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()),
                     a.z() + t * (b.z() - a.z()));
}

namespace {

void roundCoefficients(const ExactAffine& plane, double (&rounded)[4]) {
  rounded[0] = CGAL::to_double(plane.a);
  rounded[1] = CGAL::to_double(plane.b);
  rounded[2] = CGAL::to_double(plane.c);
  rounded[3] = CGAL::to_double(plane.d);
}

}  // namespace

PlaneChart::PlaneChart(const Vec3& normal, const Vec3& point)
    : plane_(planeThrough(normal, point)), axis_(dominantAxis(normal)), preserves_(normal[axis_] > 0) {
  roundCoefficients(plane_, rounded_);
}

PlaneChart::PlaneChart(const ExactAffine& plane) : plane_(plane) {
  const Vec3 normal{CGAL::to_double(plane.a), CGAL::to_double(plane.b), CGAL::to_double(plane.c)};
  axis_ = dominantAxis(normal);
  // The interval of the dropped coefficient excludes zero (it is the largest),
  // so its sign is decided exactly without forcing the exact evaluation.
  const ExactFT& dropped = axis_ == 0 ? plane.a : (axis_ == 1 ? plane.b : plane.c);
  preserves_ = CGAL::sign(dropped) == CGAL::POSITIVE;
  roundCoefficients(plane_, rounded_);
}

ExactPoint2 PlaneChart::toChart(const ExactPoint3& q) const {
  // Cyclic order (as dropAxis in scene/PolygonPlane.h) keeps orientation
  // when the dropped normal component is positive.
  switch (axis_) {
    case 0: return {q.y(), q.z()};
    case 1: return {q.z(), q.x()};
    default: return {q.x(), q.y()};
  }
}

ExactPoint3 PlaneChart::lift(const ExactFT& u, const ExactFT& v) const {
  switch (axis_) {
    case 0: return {-(plane_.b * u + plane_.c * v + plane_.d) / plane_.a, u, v};
    case 1: return {v, -(plane_.c * u + plane_.a * v + plane_.d) / plane_.b, u};
    default: return {u, v, -(plane_.a * u + plane_.b * v + plane_.d) / plane_.c};
  }
}

Vec3 PlaneChart::liftApprox(const ExactPoint2& q) const {
  const double u = CGAL::to_double(q.x()), v = CGAL::to_double(q.y());
  const double (&p)[4] = rounded_;
  switch (axis_) {
    case 0: return {-(p[1] * u + p[2] * v + p[3]) / p[0], u, v};
    case 1: return {v, -(p[2] * u + p[0] * v + p[3]) / p[1], u};
    default: return {u, v, -(p[0] * u + p[1] * v + p[3]) / p[2]};
  }
}

ExactPoint3 PlaneChart::intersectLine(const ExactPoint3& from, const ExactPoint3& through) const {
  const ExactFT f0 = plane_(from), f1 = plane_(through);
  return lerp(from, through, f0 / (f0 - f1));
}

}  // namespace penumbra
