#pragma once
// Error of an estimate against exact values, as lighting engineers read it:
// the largest, the mean and the 99th-percentile absolute difference, each
// relative to one scale (the scene's maximum irradiance), so that 0.01 reads
// "1 % of the brightest point".

#include <vector>

namespace penumbra::study {

struct ErrorStatistics {
  int points = 0;       ///< pairs compared (both finite)
  int nonFinite = 0;    ///< estimates that were NaN or infinite (not compared)
  double max = 0.0;     ///< relative to the scale
  double mean = 0.0;
  double p99 = 0.0;     ///< nearest-rank 99th percentile
};

/// |estimate[i] - exact[i]| / scale over i; pairs whose exact value is not
/// finite are skipped, non-finite estimates are counted in nonFinite. Throws
/// std::invalid_argument for different lengths or a scale that is not > 0.
ErrorStatistics relativeErrors(const std::vector<double>& estimate, const std::vector<double>& exact,
                               double scale);

}  // namespace penumbra::study
