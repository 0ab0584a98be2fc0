#include "replan/experiments/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>

namespace replan::experiments {

namespace {

// P(X <= k) for every k = 0 ... n - 1. The pmf terms are summed in log space relative to the
// largest term (at the mode), so neither tail underflows before it matters; one pass gives all
// of them, so that a caller needing many (median_ci_ranks) does not pay O(n) for each.
std::vector<double> binomial_cdfs(long n, double p) {
  const double lp = std::log(p), lq = std::log1p(-p);
  const double lgn = std::lgamma(static_cast<double>(n) + 1.0);
  auto log_pmf = [&](long i) {
    return lgn - std::lgamma(static_cast<double>(i) + 1.0) - std::lgamma(static_cast<double>(n - i) + 1.0) +
           static_cast<double>(i) * lp + static_cast<double>(n - i) * lq;
  };
  // The largest term is at the mode, floor((n + 1) p).
  const long mode = std::clamp(static_cast<long>(std::floor(static_cast<double>(n + 1) * p)), 0L, n);
  const double peak = log_pmf(mode);
  std::vector<double> below(static_cast<std::size_t>(n));
  double sum = 0.0;
  for (long i = 0; i <= n; ++i) {
    sum += std::exp(log_pmf(i) - peak);
    if (i < n) below[static_cast<std::size_t>(i)] = sum;
  }
  for (double& b : below) b = std::clamp(b / sum, 0.0, 1.0);
  return below;
}

// binomial_cdf for every k from a table of binomial_cdfs (the edge cases included).
class BinomialCdf {
 public:
  BinomialCdf(long n, double p) : n_(n), p_(p) {
    if (n > 0 && p > 0.0 && p < 1.0) table_ = binomial_cdfs(n, p);
  }
  double operator()(long k) const {
    if (k < 0) return 0.0;
    if (k >= n_) return 1.0;
    if (p_ <= 0.0) return 1.0;
    if (p_ >= 1.0) return 0.0;
    return table_[static_cast<std::size_t>(k)];
  }

 private:
  long n_;
  double p_;
  std::vector<double> table_;
};

}  // namespace

double binomial_cdf(long k, long n, double p) { return BinomialCdf(n, p)(k); }

namespace {

// The p in [0, 1] where the decreasing function f(p) crosses `target`, by bisection.
template <class F>
double solve_decreasing(F f, double target) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (f(mid) > target)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Interval clopper_pearson(long k, long n, double confidence) {
  if (n <= 0) return {0.0, 1.0};
  k = std::clamp(k, 0L, n);
  // A report asks for the same few (k, n) many times (every query of a success curve, every
  // table): each costs 400 CDF evaluations, so they are remembered.
  static std::mutex mutex;
  static std::map<std::tuple<long, long, double>, Interval> known;
  const auto key = std::make_tuple(k, n, confidence);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = known.find(key); it != known.end()) return it->second;
  }
  const double alpha = 1.0 - confidence;
  Interval r{0.0, 1.0};
  // Lower bound: the p at which P(X >= k) = alpha / 2, i.e. 1 - cdf(k - 1) = alpha / 2.
  // P(X <= k - 1 | p) decreases in p.
  if (k > 0) r.lo = solve_decreasing([&](double p) { return binomial_cdf(k - 1, n, p); }, 1.0 - alpha / 2);
  // Upper bound: the p at which P(X <= k) = alpha / 2.
  if (k < n) r.hi = solve_decreasing([&](double p) { return binomial_cdf(k, n, p); }, alpha / 2);
  const std::lock_guard<std::mutex> lock(mutex);
  known.emplace(key, r);
  return r;
}

MedianRanks median_ci_ranks(std::size_t n, double confidence) {
  MedianRanks best{0, n + 1, 1.0};
  if (n == 0) return best;
  const long nn = static_cast<long>(n);
  const BinomialCdf cdf(nn, 0.5);
  // Coverage of [l, n + 1 - l] is P(l <= B <= n - l) = cdf(n - l) - cdf(l - 1); it falls as l
  // grows, so take the largest l that still reaches the confidence.
  for (long l = 1; 2 * l <= nn + 1; ++l) {
    const double coverage = cdf(nn - l) - cdf(l - 1);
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
  m.median = median(v);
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
