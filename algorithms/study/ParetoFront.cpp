#include "study/ParetoFront.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra::study {

std::vector<int> paretoFront(const std::vector<TimeErrorPoint>& points) {
  std::vector<int> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::isfinite(points[i].seconds) && std::isfinite(points[i].error)) order.push_back(static_cast<int>(i));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto& p = points[static_cast<std::size_t>(a)];
    const auto& q = points[static_cast<std::size_t>(b)];
    return p.seconds != q.seconds ? p.seconds < q.seconds : p.error < q.error;
  });
  // Sweeping by time, a point is on the front when it beats every faster error.
  std::vector<int> front;
  double bestError = std::numeric_limits<double>::infinity();
  for (int i : order) {
    if (points[static_cast<std::size_t>(i)].error < bestError) {
      front.push_back(i);
      bestError = points[static_cast<std::size_t>(i)].error;
    }
  }
  return front;
}

}  // namespace penumbra::study
