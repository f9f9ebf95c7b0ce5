#pragma once
// The two questions of issue 7, answered from a study's summaries:
//  - in the time of one exact incremental frame, what error does Monte
//    Carlo reach (its error interpolated log-log between ray counts)?
//  - how long does Monte Carlo take to reach a target error (1 %) at the
//    mesh's vertices, and how many times the exact incremental frame is that?
// Outside the measured ray counts the last two points' log-log slope is
// extended, and the answer says it was extrapolated.

#include <string>
#include <vector>

#include "study/StudySummary.h"

namespace penumbra::study {

struct TradeOffAnswer {
  bool available = false;   ///< the summaries had what the question needs
  bool extrapolated = false;
  double value = 0.0;       ///< an error (relative) or a time (seconds)
};

struct TradeOff {
  std::string statistic;             ///< "p99", "mean" or "max"
  std::string pointSet;
  double exactSeconds = 0.0;         ///< exact-incremental time per frame (exact-full when none)
  bool exactIsIncremental = false;
  TradeOffAnswer monteCarloErrorInExactTime;
  double targetError = 0.01;
  TradeOffAnswer monteCarloSecondsToTarget;
  double timesLongerThanExact = 0.0;  ///< monteCarloSecondsToTarget / exactSeconds
};

TradeOff answerTradeOff(const std::vector<MethodSummary>& summaries, const std::string& pointSet,
                        const std::string& statistic, double targetError = 0.01);

/// log-log interpolation of y(x) through points sorted by x, extended by the
/// end segments' slopes outside them.
TradeOffAnswer interpolateLogLog(const std::vector<std::pair<double, double>>& points, double x);

}  // namespace penumbra::study
