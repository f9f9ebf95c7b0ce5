#pragma once
// Linear interpolation of a lit triangle mesh at arbitrary points: what a
// renderer shows between the vertices of a refined discontinuity mesh or of
// a uniform mesh. Triangles are bucketed per polygon on a regular 2D grid in
// the polygon's plane, so a query looks at a few triangles only.

#include <memory>
#include <vector>

#include "meshing/ShadowSolution.h"
#include "scene/Scene.h"

namespace penumbra::study {

class TriangleLocator {
 public:
  /// Keeps a copy of `triangles`; `frame` gives each polygon's plane.
  TriangleLocator(const FrameGeometry& frame, std::vector<LitTriangle> triangles);
  ~TriangleLocator();
  TriangleLocator(TriangleLocator&&) noexcept;
  TriangleLocator& operator=(TriangleLocator&&) noexcept;

  /// The triangle of polygon `polygonId` containing p (projected onto the
  /// plane), the one p is least outside of when p lies on shared edges or
  /// within rounding of the polygon's outline; -1 when none is within 1e-9
  /// of the triangle's size.
  int locate(const Vec3& p, int polygonId) const;
  /// Barycentric interpolation of the corner irradiance of locate(p); NaN
  /// when no triangle is found.
  double interpolate(const Vec3& p, int polygonId) const;

  const std::vector<LitTriangle>& triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::study
