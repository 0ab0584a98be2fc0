#pragma once
// The quantile and median every part of replan reports (run summaries, experiment tables,
// arm reports, benchmarks), so that "p99" and "median" mean the same everywhere.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace replan {

// The p-quantile (p in [0, 1], clamped) by linear interpolation between the closest ranks:
// with the n values sorted as x[0] <= ... <= x[n-1] and h = p (n - 1), the result is
// x[floor(h)] + (h - floor(h)) (x[floor(h) + 1] - x[floor(h)]). This is numpy's default
// (numpy.quantile(..., method='linear'), R's type 7). Infinite values are allowed: an
// interpolation towards +inf is +inf, and a quantile that falls exactly on a value is that
// value. NaN for no values.
inline double quantile(std::vector<double> v, double p) {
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

// quantile(values, 0.5): the middle value, or the mean of the two middle values for an even
// count; +inf propagates (a median that falls on failed runs counted as +inf is +inf).
inline double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }

}  // namespace replan
