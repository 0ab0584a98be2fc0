#include "replan/core/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace replan {

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double h = std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double t = h - static_cast<double>(lo);
  // Exact hits and equal neighbours return the value itself: 0 * inf and inf - inf would be NaN.
  if (t == 0.0 || v[lo] == v[hi]) return v[lo];
  // (1 - t) a + t b is exact at t = 1/2, so the even-count median is the mean of the middle two.
  return (1.0 - t) * v[lo] + t * v[hi];
}

double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }

}  // namespace replan
