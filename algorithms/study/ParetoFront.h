#pragma once
// The Pareto front of (time, error) points: those no other point beats in
// both, i.e. the best error one can buy for each time.

#include <vector>

namespace penumbra::study {

struct TimeErrorPoint {
  double seconds = 0.0;
  double error = 0.0;
};

/// Indices into `points` of the non-dominated ones (no other point has
/// seconds <= and error <= with one of them strictly less), by increasing
/// time. Points with a non-finite coordinate are ignored.
std::vector<int> paretoFront(const std::vector<TimeErrorPoint>& points);

}  // namespace penumbra::study
