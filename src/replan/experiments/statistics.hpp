#pragma once
// The statistics of Sabbadini et al.'s Table I and Figure 4: Clopper-Pearson intervals for
// success rates, medians with nonparametric (order-statistic) confidence intervals where
// failures count as +infinity, success rate at query n, and ranks across planners.
#include <cstddef>
#include <limits>
#include <vector>

#include "replan/core/statistics.hpp"  // quantile, median

namespace replan::experiments {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// P(X <= k) for X ~ Binomial(n, p), summed in log space (exact to rounding for any n).
double binomial_cdf(long k, long n, double p);

// Exact (Clopper-Pearson) two-sided interval for a proportion of `successes` out of `n`
// trials, as fractions in [0, 1]. confidence = 0.95 gives the 95% interval. n = 0 gives [0, 1].
Interval clopper_pearson(long successes, long n, double confidence = 0.95);

// The order statistics (1-based ranks) that bound a nonparametric confidence interval for the
// median of n samples: the symmetric pair [l, u] = [l, n + 1 - l] with the largest l whose
// coverage P(l <= B < u), B ~ Binomial(n, 1/2), is at least `confidence`. When no pair reaches
// it (n < 6 at 95%), l = 0 and u = n + 1: the interval is unbounded on both sides.
struct MedianRanks {
  std::size_t lower = 0;  // 1-based; 0 means -infinity
  std::size_t upper = 0;  // 1-based; n + 1 means +infinity
  double coverage = 1.0;
};
MedianRanks median_ci_ranks(std::size_t n, double confidence = 0.95);

struct MedianEstimate {
  double median = std::numeric_limits<double>::quiet_NaN();
  Interval ci{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::size_t n = 0;
};
// Median (mean of the middle two for even n; +inf propagates) and its order-statistic CI.
// Values may hold +inf (failed runs). Empty input gives NaNs.
MedianEstimate median_with_ci(std::vector<double> values, double confidence = 0.95);

// A run as the success-at-query statistic sees it: whether it reached the goal and the
// 1-based index of the query at which it failed (ignored when it succeeded).
struct RunProgress {
  bool success = false;
  int failed_at_query = 0;
};
// Success rate at query n = 1 ... max_query: the fraction of runs that have not failed at or
// before query n (a failed run counts as failed for every later query; a run that reached the
// goal counts as successful for every query). Entry n - 1 holds query n.
std::vector<double> success_at_query(const std::vector<RunProgress>& runs, int max_query);
// The counts behind it (successes at query n), for the intervals.
std::vector<long> successes_at_query(const std::vector<RunProgress>& runs, int max_query);

// Competition ranks (1 = smallest; equal values share the smallest rank, +inf ties too).
// NaN values get rank NaN.
std::vector<double> ranks_ascending(const std::vector<double>& values);

}  // namespace replan::experiments
