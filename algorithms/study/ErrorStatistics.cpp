#include "study/ErrorStatistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace penumbra::study {

ErrorStatistics relativeErrors(const std::vector<double>& estimate, const std::vector<double>& exact,
                               double scale) {
  if (estimate.size() != exact.size())
    throw std::invalid_argument("relativeErrors: estimate and exact values differ in length");
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("relativeErrors: the scale must be a finite number > 0");
  ErrorStatistics s;
  std::vector<double> errors;
  errors.reserve(exact.size());
  for (std::size_t i = 0; i < exact.size(); ++i) {
    if (!std::isfinite(exact[i])) continue;
    if (!std::isfinite(estimate[i])) {
      ++s.nonFinite;
      continue;
    }
    errors.push_back(std::abs(estimate[i] - exact[i]) / scale);
  }
  s.points = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  double sum = 0.0;
  for (double e : errors) sum += e;
  s.mean = sum / static_cast<double>(errors.size());
  std::sort(errors.begin(), errors.end());
  s.max = errors.back();
  // Nearest rank: the smallest error with at least 99 % of the errors <= it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(errors.size())));
  s.p99 = errors[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

}  // namespace penumbra::study
