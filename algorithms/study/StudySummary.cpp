#include "study/StudySummary.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>

namespace penumbra::study {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<MethodSummary> summarizeByMethod(const std::vector<StudyRow>& rows) {
  using Key = std::tuple<std::string, double, std::string>;
  std::map<Key, std::vector<const StudyRow*>> groups;
  std::vector<Key> order;
  for (const StudyRow& row : rows) {
    Key key{row.method, row.parameter, row.pointSet};
    auto [it, inserted] = groups.try_emplace(key);
    if (inserted) order.push_back(key);
    it->second.push_back(&row);
  }
  std::vector<MethodSummary> summaries;
  for (const Key& key : order) {
    const auto& group = groups[key];
    MethodSummary s;
    s.method = std::get<0>(key);
    s.parameter = std::get<1>(key);
    s.pointSet = std::get<2>(key);
    s.parameterName = group.front()->parameterName;
    s.frames = static_cast<int>(group.size());
    std::vector<double> seconds, maxes, means, p99s;
    for (const StudyRow* r : group) {
      seconds.push_back(r->secondsPerFrame);
      maxes.push_back(r->error.max);
      means.push_back(r->error.mean);
      p99s.push_back(r->error.p99);
      s.resultBytes = std::max(s.resultBytes, r->resultBytes);
    }
    s.secondsPerFrame = median(seconds);
    s.maxError = median(maxes);
    s.meanError = median(means);
    s.p99Error = median(p99s);
    summaries.push_back(s);
  }
  return summaries;
}

std::string methodLabel(const std::string& method, double parameter) {
  char text[96];
  if (method == "refined")
    std::snprintf(text, sizeof text, "refined %g %%", 100.0 * parameter);
  else if (method == "uniform")
    std::snprintf(text, sizeof text, "uniform %g m", parameter);
  else if (method == "monte-carlo")
    std::snprintf(text, sizeof text, "Monte Carlo %g rays", parameter);
  else if (method == "exact-incremental")
    std::snprintf(text, sizeof text, "exact incremental");
  else if (method == "exact-full")
    std::snprintf(text, sizeof text, "exact full");
  else
    std::snprintf(text, sizeof text, "%s", method.c_str());
  return text;
}

double errorOf(const MethodSummary& s, const std::string& statistic) {
  if (statistic == "max") return s.maxError;
  if (statistic == "mean") return s.meanError;
  if (statistic == "p99") return s.p99Error;
  throw std::invalid_argument("error statistic '" + statistic + "': expected max, mean or p99");
}

}  // namespace penumbra::study
