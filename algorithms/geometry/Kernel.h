#pragma once
// The one header of exact geometry typedefs. Topology is decided with exact
// predicates; the reference path also constructs exactly (Epeck), so a
// projected vertex is the true rational point and labels compare exactly.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "geometry/Vec3.h"

namespace penumbra {

/// Exact constructions (lazy, filtered): the reference path and labels.
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
/// Exact predicates on double input: validation and classification.
using FilteredKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

using ExactFT = ExactKernel::FT;
using ExactPoint3 = ExactKernel::Point_3;
using ExactVector3 = ExactKernel::Vector_3;
using ExactPlane3 = ExactKernel::Plane_3;
using ExactSegment3 = ExactKernel::Segment_3;
using ExactPoint2 = ExactKernel::Point_2;
using ExactSegment2 = ExactKernel::Segment_2;

inline ExactPoint3 toExact(const Vec3& v) { return ExactPoint3(v.x, v.y, v.z); }
inline Vec3 toVec3(const ExactPoint3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
/// The point rounded to doubles from its exact value. toVec3 of a lazy point
/// gives its interval's midpoint until something asks for the exact value,
/// and the nearest doubles after: a few ulps that depend on what else was
/// evaluated before. Where those ulps decide something (the point a sliver's
/// aspect is solved at), this one is the same whatever the history.
inline Vec3 roundedExactly(const ExactPoint3& p) {
  return {CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y())), CGAL::to_double(CGAL::exact(p.z()))};
}
inline FilteredKernel::Point_3 toFiltered(const Vec3& v) { return {v.x, v.y, v.z}; }

/// a == b, with exact values asked for only where the intervals cannot
/// tell. CGAL's Equal_2 turns its x comparison into a bool before it looks
/// at y, so points with overlapping x intervals and apart in y (the ends of
/// a projected edge parallel to a chart axis: common under axis-aligned
/// occluders) cost an exact evaluation of both.
inline bool samePoint(const ExactPoint2& a, const ExactPoint2& b) {
  const auto &p = a.approx(), &q = b.approx();
  if (CGAL::certainly(p.x() != q.x()) || CGAL::certainly(p.y() != q.y())) return false;
  return a == b;
}

}  // namespace penumbra
