#pragma once
// The Monte Carlo baseline: irradiance at a point estimated by stratified
// sampling of each light, visibility by Embree 3 shadow rays. Independent of
// the exact paths (issue 2 reference, issue 3 mesh), so the known-answer
// scenes can check all of them against it.

#include <cstdint>
#include <memory>

#include "geometry/Vec3.h"
#include "scene/Scene.h"

namespace penumbra {

class MonteCarloIrradiance {
 public:
  struct Estimate {
    double mean = 0.0;           ///< W·m⁻² (all lights)
    double standardError = 0.0;  ///< of `mean`; conservative (see estimate())
    int rays = 0;                ///< light samples drawn (shadow rays cast or
                                 ///< skipped as facing away), all lights
  };

  /// Builds one Embree scene of every polygon of `frame` (ear-clipped into
  /// triangles). Keeps copies: `scene` and `frame` may go after construction.
  MonteCarloIrradiance(const Scene& scene, const FrameGeometry& frame);
  ~MonteCarloIrradiance();
  MonteCarloIrradiance(const MonteCarloIrradiance&) = delete;
  MonteCarloIrradiance& operator=(const MonteCarloIrradiance&) = delete;

  /// Estimates E(p) = Σ_lights L ∫_light cosθ_p cosθ_x / r² V dA on the front
  /// of polygon `receiverId`. Each light is split into a fan of triangles; a
  /// triangle of area A_t gets a k x k jittered grid, k = max(2,
  /// round(sqrt(raysPerLight · A_t / A_light))), mapped onto it area-
  /// preservingly. Light samples behind the receiver's plane or behind the
  /// light count as zero (the receiver sees only what is in front of it).
  /// V: an Embree occlusion ray from p, tnear 1e-7 of the scene size (plus a
  /// few float ulps of |p|), tfar r·(1 − 1e-7); the receiver itself and the
  /// polygons lying in the light's plane (contract: they do not occlude it)
  /// never block. The standard error treats each stratum's samples as
  /// independent (an overestimate for jittered sampling). Deterministic for a
  /// given seed; thread-safe. Throws std::invalid_argument for a bad
  /// receiverId or raysPerLight < 1.
  Estimate estimate(const Vec3& p, int receiverId, int raysPerLight, std::uint64_t seed) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
