#include "study/TradeOff.h"

#include <algorithm>
#include <cmath>

namespace penumbra::study {

TradeOffAnswer interpolateLogLog(const std::vector<std::pair<double, double>>& points, double x) {
  TradeOffAnswer answer;
  std::vector<std::pair<double, double>> p;
  for (const auto& q : points)
    if (q.first > 0.0 && q.second > 0.0 && std::isfinite(q.first) && std::isfinite(q.second)) p.push_back(q);
  std::sort(p.begin(), p.end());
  if (p.size() < 2 || !(x > 0.0)) return answer;
  std::size_t i = 0;
  while (i + 2 < p.size() && x > p[i + 1].first) ++i;
  const double x0 = std::log(p[i].first), x1 = std::log(p[i + 1].first);
  const double y0 = std::log(p[i].second), y1 = std::log(p[i + 1].second);
  if (x1 == x0) return answer;
  const double lx = std::log(x);
  answer.available = true;
  answer.extrapolated = x < p.front().first || x > p.back().first;
  answer.value = std::exp(y0 + (y1 - y0) * (lx - x0) / (x1 - x0));
  return answer;
}

TradeOff answerTradeOff(const std::vector<MethodSummary>& summaries, const std::string& pointSet,
                        const std::string& statistic, double targetError) {
  TradeOff t;
  t.statistic = statistic;
  t.pointSet = pointSet;
  t.targetError = targetError;
  double full = -1.0;
  std::vector<std::pair<double, double>> errorByTime, timeByError;
  for (const MethodSummary& s : summaries) {
    if (s.pointSet != pointSet) continue;
    if (s.method == "exact-incremental") {
      t.exactSeconds = s.secondsPerFrame;
      t.exactIsIncremental = true;
    }
    if (s.method == "exact-full") full = s.secondsPerFrame;
    if (s.method == "monte-carlo") {
      const double e = errorOf(s, statistic);
      errorByTime.emplace_back(s.secondsPerFrame, e);
      timeByError.emplace_back(e, s.secondsPerFrame);
    }
  }
  if (!t.exactIsIncremental) t.exactSeconds = full;
  if (t.exactSeconds > 0.0) t.monteCarloErrorInExactTime = interpolateLogLog(errorByTime, t.exactSeconds);
  t.monteCarloSecondsToTarget = interpolateLogLog(timeByError, targetError);
  if (t.monteCarloSecondsToTarget.available && t.exactSeconds > 0.0)
    t.timesLongerThanExact = t.monteCarloSecondsToTarget.value / t.exactSeconds;
  return t;
}

}  // namespace penumbra::study
