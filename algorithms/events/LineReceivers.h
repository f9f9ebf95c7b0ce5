#pragma once
// Which of the polygons a line meets beyond its generators receive its
// event: shared by the pencil sweep and the EEE sampler.

#include <cstddef>
#include <vector>

#include "geometry/Kernel.h"
#include "scene/HidingRule.h"

namespace penumbra {

/// A polygon met along a line, `distance` growing away from the light.
struct LineHit {
  ExactFT distance;
  int polygonId = -1;
};

/// The indices of the hits the line reaches, nearest first: the nearest,
/// every other met at the same point (coincident receivers, each gathering
/// the same light), and every farther one that each nearer polygon is exempt
/// from hiding (`exempt`, the reference's rule: a copy of the receiver a
/// rounding error in front of it). `hits` must be sorted by distance.
std::vector<std::size_t> reachedHits(const std::vector<LineHit>& hits, const HidingExemption& exempt);

}  // namespace penumbra
