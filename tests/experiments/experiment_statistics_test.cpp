// The statistics of the experiment report against the intervals printed in Sabbadini et al.'s Table I and
// against Boost.Math (an independent implementation of the beta and binomial distributions).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#if __has_include(<boost/math/distributions/beta.hpp>)
#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/binomial.hpp>
#define REPLAN_HAVE_BOOST_MATH 1
#endif

#include "replan/experiments/statistics.hpp"

namespace replan::experiments {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ExperimentStatistics, ClopperPearsonMatchesThePublishedIntervals) {
  struct V {
    long k, n;
    double lo, hi;  // percent, one decimal as printed in Sabbadini et al.
  };
  for (const V v :
       {V{91, 100, 83.6, 95.8}, V{79, 100, 69.7, 86.5}, V{100, 100, 96.4, 100.0}, V{1, 100, 0.0, 5.4}}) {
    const Interval ci = clopper_pearson(v.k, v.n);
    EXPECT_NEAR(100.0 * ci.lo, v.lo, 0.05) << v.k << "/" << v.n;
    EXPECT_NEAR(100.0 * ci.hi, v.hi, 0.05) << v.k << "/" << v.n;
  }
  EXPECT_EQ(clopper_pearson(100, 100).hi, 1.0);
  EXPECT_EQ(clopper_pearson(0, 100).lo, 0.0);
  EXPECT_NEAR(clopper_pearson(0, 100).hi, 0.0362, 5e-4);
}

TEST(ExperimentStatistics, MedianIntervalOrderStatisticsForOneHundred) {
  const MedianRanks r = median_ci_ranks(100);
  EXPECT_EQ(r.lower, 40u);
  EXPECT_EQ(r.upper, 61u);
  EXPECT_NEAR(r.coverage, 0.9648, 5e-5);
  // Too few samples for 95%: unbounded on both sides.
  const MedianRanks small = median_ci_ranks(5);
  EXPECT_EQ(small.lower, 0u);
  EXPECT_EQ(small.upper, 6u);
  EXPECT_EQ(median_ci_ranks(6).lower, 1u);  // 1 - 2 / 64 = 0.969
}

TEST(ExperimentStatistics, MedianWithFailuresAsInfinity) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i <= 70 ? i : kInf);
  const MedianEstimate m = median_with_ci(v);
  EXPECT_DOUBLE_EQ(m.median, 50.5);
  EXPECT_DOUBLE_EQ(m.ci.lo, 40.0);  // order statistic 40
  EXPECT_DOUBLE_EQ(m.ci.hi, 61.0);  // order statistic 61
  // More than half failed: the median itself is infinite.
  std::vector<double> w(100, kInf);
  for (int i = 0; i < 40; ++i) w[static_cast<std::size_t>(i)] = i;
  const MedianEstimate mw = median_with_ci(w);
  EXPECT_TRUE(std::isinf(mw.median));
  EXPECT_DOUBLE_EQ(mw.ci.lo, 39.0);
  EXPECT_TRUE(std::isinf(mw.ci.hi));
  // Order does not matter; odd n takes the middle value.
  const MedianEstimate odd = median_with_ci({5.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(odd.median, 3.0);
  EXPECT_TRUE(std::isinf(odd.ci.lo) && odd.ci.lo < 0);
}

TEST(ExperimentStatistics, SuccessAtQueryCarriesFailuresForward) {
  // Run A reaches the goal after 3 queries; B fails at query 2; C fails at query 4.
  const std::vector<RunProgress> runs{{true, 0}, {false, 2}, {false, 4}};
  const auto s = success_at_query(runs, 5);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_DOUBLE_EQ(s[0], 1.0);
  EXPECT_DOUBLE_EQ(s[1], 2.0 / 3.0);  // B failed at query 2
  EXPECT_DOUBLE_EQ(s[2], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s[3], 1.0 / 3.0);  // C failed at query 4
  EXPECT_DOUBLE_EQ(s[4], 1.0 / 3.0);  // the global success rate
}

TEST(ExperimentStatistics, CompetitionRanks) {
  const auto r = ranks_ascending({3.0, 1.0, kInf, 1.0, kInf, std::nan("")});
  EXPECT_EQ(r[0], 3.0);
  EXPECT_EQ(r[1], 1.0);
  EXPECT_EQ(r[2], 4.0);
  EXPECT_EQ(r[3], 1.0);
  EXPECT_EQ(r[4], 4.0);
  EXPECT_TRUE(std::isnan(r[5]));
}

#ifdef REPLAN_HAVE_BOOST_MATH
TEST(ExperimentStatistics, ClopperPearsonAgreesWithBoostBetaQuantiles) {
  for (const long n : {1L, 2L, 7L, 10L, 40L, 100L, 333L, 1000L}) {
    for (long k = 0; k <= n; k += std::max(1L, n / 23)) {
      const Interval ci = clopper_pearson(k, n);
      const double lo =
          k == 0 ? 0.0
                 : boost::math::quantile(boost::math::beta_distribution<double>(
                                             static_cast<double>(k), static_cast<double>(n - k + 1)),
                                         0.025);
      const double hi =
          k == n ? 1.0
                 : boost::math::quantile(boost::math::beta_distribution<double>(static_cast<double>(k + 1),
                                                                                static_cast<double>(n - k)),
                                         0.975);
      EXPECT_NEAR(ci.lo, lo, 1e-9) << k << "/" << n;
      EXPECT_NEAR(ci.hi, hi, 1e-9) << k << "/" << n;
    }
  }
}

TEST(ExperimentStatistics, BinomialCdfAndMedianCoverageAgreeWithBoost) {
  for (const long n : {1L, 6L, 10L, 57L, 100L, 1000L})
    for (const double p : {0.01, 0.3, 0.5, 0.93})
      for (long k = 0; k < n; k += std::max(1L, n / 17))
        EXPECT_NEAR(binomial_cdf(k, n, p),
                    boost::math::cdf(boost::math::binomial_distribution<double>(static_cast<double>(n), p),
                                     static_cast<double>(k)),
                    1e-10)
            << k << " " << n << " " << p;
  for (const std::size_t n : {6u, 10u, 20u, 50u, 100u, 101u, 400u, 1000u}) {
    const MedianRanks r = median_ci_ranks(n);
    const boost::math::binomial_distribution<double> b(static_cast<double>(n), 0.5);
    auto coverage = [&](std::size_t l) {
      return boost::math::cdf(b, static_cast<double>(n - l)) -
             boost::math::cdf(b, static_cast<double>(l) - 1.0);
    };
    EXPECT_NEAR(r.coverage, coverage(r.lower), 1e-10) << n;
    EXPECT_GE(r.coverage, 0.95) << n;
    EXPECT_LT(coverage(r.lower + 1), 0.95) << n;  // the narrowest symmetric pair
    EXPECT_EQ(r.upper, n + 1 - r.lower);
  }
}
#else
TEST(ExperimentStatistics, ClopperPearsonAgreesWithBoostBetaQuantiles) {
  GTEST_SKIP() << "Boost.Math is not installed (libboost-dev; scripts/install-deps.sh installs it)";
}
#endif

}  // namespace
}  // namespace replan::experiments
