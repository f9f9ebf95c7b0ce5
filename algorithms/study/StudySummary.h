#pragma once
// The study's rows folded over frames: per method, parameter and point set,
// the median time per frame and the median errors, as the plots and the
// documentation show them.

#include <string>
#include <vector>

#include "study/AccuracyStudy.h"

namespace penumbra::study {

struct MethodSummary {
  std::string method;
  std::string parameterName;
  double parameter = 0.0;
  std::string pointSet;
  int frames = 0;                 ///< rows folded
  double secondsPerFrame = 0.0;   ///< median over frames
  double maxError = 0.0;          ///< medians over frames of each statistic
  double meanError = 0.0;
  double p99Error = 0.0;
  long long resultBytes = 0;      ///< largest over frames
};

/// One summary per (method, parameter, point set), in the rows' first-seen order.
std::vector<MethodSummary> summarizeByMethod(const std::vector<StudyRow>& rows);

/// "exact incremental", "refined 1 %", "uniform 0.1 m", "Monte Carlo 256 rays", "reference".
std::string methodLabel(const std::string& method, double parameter);

/// The statistic named "max", "mean" or "p99" of a summary; throws
/// std::invalid_argument for another name.
double errorOf(const MethodSummary& s, const std::string& statistic);

}  // namespace penumbra::study
