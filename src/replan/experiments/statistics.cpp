#include "replan/experiments/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace replan::experiments {

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double idx = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(idx));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (idx - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double binomial_cdf(long k, long n, double p) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  if (p <= 0.0) return 1.0;
  if (p >= 1.0) return 0.0;
  // Sum the pmf terms from the mode outwards in log space, relative to the largest term, so
  // neither tail underflows before it matters.
  const double lp = std::log(p), lq = std::log1p(-p);
  const double lgn = std::lgamma(static_cast<double>(n) + 1.0);
  auto log_pmf = [&](long i) {
    return lgn - std::lgamma(static_cast<double>(i) + 1.0) -
           std::lgamma(static_cast<double>(n - i) + 1.0) + static_cast<double>(i) * lp +
           static_cast<double>(n - i) * lq;
  };
  // The largest term is at the mode, floor((n + 1) p).
  const long mode = std::clamp(static_cast<long>(std::floor(static_cast<double>(n + 1) * p)), 0L, n);
  const double peak = log_pmf(mode);
  double below = 0.0, total = 0.0;
  for (long i = 0; i <= n; ++i) {
    const double t = std::exp(log_pmf(i) - peak);
    total += t;
    if (i <= k) below += t;
  }
  return std::clamp(below / total, 0.0, 1.0);
}

namespace {

// The p in [0, 1] where the decreasing function f(p) crosses `target`, by bisection.
template <class F>
double solve_decreasing(F f, double target) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) > target) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Interval clopper_pearson(long k, long n, double confidence) {
  if (n <= 0) return {0.0, 1.0};
  k = std::clamp(k, 0L, n);
  const double alpha = 1.0 - confidence;
  Interval r{0.0, 1.0};
  // Lower bound: the p at which P(X >= k) = alpha / 2, i.e. 1 - cdf(k - 1) = alpha / 2.
  // P(X <= k - 1 | p) decreases in p.
  if (k > 0) r.lo = solve_decreasing([&](double p) { return binomial_cdf(k - 1, n, p); }, 1.0 - alpha / 2);
  // Upper bound: the p at which P(X <= k) = alpha / 2.
  if (k < n) r.hi = solve_decreasing([&](double p) { return binomial_cdf(k, n, p); }, alpha / 2);
  return r;
}

MedianRanks median_ci_ranks(std::size_t n, double confidence) {
  MedianRanks best{0, n + 1, 1.0};
  if (n == 0) return best;
  const long nn = static_cast<long>(n);
  // Coverage of [l, n + 1 - l] is P(l <= B <= n - l) = cdf(n - l) - cdf(l - 1); it falls as l
  // grows, so take the largest l that still reaches the confidence.
  for (long l = 1; 2 * l <= nn + 1; ++l) {
    const double coverage = binomial_cdf(nn - l, nn, 0.5) - binomial_cdf(l - 1, nn, 0.5);
    if (coverage < confidence) break;
    best = {static_cast<std::size_t>(l), static_cast<std::size_t>(nn + 1 - l), coverage};
  }
  return best;
}

MedianEstimate median_with_ci(std::vector<double> v, double confidence) {
  MedianEstimate m;
  m.n = v.size();
  if (v.empty()) return m;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  m.median = n % 2 == 1 ? v[n / 2] : (std::isinf(v[n / 2]) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
  const MedianRanks r = median_ci_ranks(n, confidence);
  constexpr double inf = std::numeric_limits<double>::infinity();
  m.ci.lo = r.lower == 0 ? -inf : v[r.lower - 1];
  m.ci.hi = r.upper > n ? inf : v[r.upper - 1];
  return m;
}

std::vector<long> successes_at_query(const std::vector<RunProgress>& runs, int max_query) {
  std::vector<long> out(static_cast<std::size_t>(std::max(0, max_query)), 0);
  for (int q = 1; q <= max_query; ++q)
    for (const auto& r : runs)
      if (r.success || r.failed_at_query > q) ++out[static_cast<std::size_t>(q - 1)];
  return out;
}

std::vector<double> success_at_query(const std::vector<RunProgress>& runs, int max_query) {
  const auto counts = successes_at_query(runs, max_query);
  std::vector<double> out(counts.size(), 0.0);
  if (runs.empty()) return out;
  for (std::size_t i = 0; i < counts.size(); ++i)
    out[i] = static_cast<double>(counts[i]) / static_cast<double>(runs.size());
  return out;
}

std::vector<double> ranks_ascending(const std::vector<double>& values) {
  std::vector<double> ranks(values.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i])) continue;
    int smaller = 0;
    for (const double w : values)
      if (!std::isnan(w) && w < values[i]) ++smaller;
    ranks[i] = 1.0 + smaller;
  }
  return ranks;
}

}  // namespace replan::experiments
