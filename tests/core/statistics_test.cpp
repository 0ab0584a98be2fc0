// The one quantile and median of replan (core/statistics.hpp) against numpy.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "replan/core/statistics.hpp"

namespace replan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Reference {
  std::vector<double> values;
  double p;
  double expected;
};

TEST(Statistics, QuantileMatchesNumpyLinear) {
  // numpy.quantile(values, p, method='linear') (numpy 1.24), unsorted input on purpose.
  const std::vector<Reference> refs{
      {{40, 10, 30, 20}, 0.0, 10.0},
      {{40, 10, 30, 20}, 0.1, 13.0},
      {{40, 10, 30, 20}, 0.25, 17.5},
      {{40, 10, 30, 20}, 0.26, 17.8},
      {{40, 10, 30, 20}, 0.5, 25.0},
      {{40, 10, 30, 20}, 0.95, 38.5},
      {{40, 10, 30, 20}, 0.99, 39.699999999999996},
      {{40, 10, 30, 20}, 1.0, 40.0},
      {{3.5}, 0.0, 3.5},
      {{3.5}, 0.99, 3.5},
      {{1, 2}, 0.1, 1.1},
      {{1, 2}, 0.99, 1.99},
      {{0.1, 0.7, 0.2, 0.9, 0.4}, 0.1, 0.14},
      {{0.1, 0.7, 0.2, 0.9, 0.4}, 0.26, 0.20800000000000002},
      {{0.1, 0.7, 0.2, 0.9, 0.4}, 0.5, 0.4},
      {{0.1, 0.7, 0.2, 0.9, 0.4}, 0.9, 0.8200000000000001},
      {{0.1, 0.7, 0.2, 0.9, 0.4}, 0.99, 0.892},
      {{5, 1, 4, 2, 3, 9, 7}, 0.25, 2.5},
      {{5, 1, 4, 2, 3, 9, 7}, 0.26, 2.56},
      {{5, 1, 4, 2, 3, 9, 7}, 0.95, 8.399999999999999},
      {{5, 1, 4, 2, 3, 9, 7}, 0.99, 8.879999999999999},
  };
  for (const auto& r : refs) EXPECT_DOUBLE_EQ(quantile(r.values, r.p), r.expected) << "p = " << r.p;
}

TEST(Statistics, QuantileIsNotNearestRank) {
  // Nearest rank would give 40 (the largest of four) for p = 0.99 and 20 for p = 0.5.
  EXPECT_LT(quantile({40, 10, 30, 20}, 0.99), 40.0);
  EXPECT_EQ(quantile({40, 10, 30, 20}, 0.5), 25.0);
}

TEST(Statistics, QuantileWithInfinitiesAndEdges) {
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  EXPECT_EQ(quantile({1, kInf}, 0.0), 1.0);  // exactly on a finite value, not 0 * inf
  EXPECT_EQ(quantile({1, kInf}, 0.5), kInf);
  EXPECT_EQ(quantile({kInf, kInf, 1}, 0.75), kInf);  // between two infinities, not inf - inf
  EXPECT_EQ(quantile({1, 2, 3}, -0.5), 1.0);         // p clamped to [0, 1]
  EXPECT_EQ(quantile({1, 2, 3}, 1.5), 3.0);
}

TEST(Statistics, MedianIsTheMiddleOrTheMeanOfTheMiddleTwo) {
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({0.1, 0.2}), 0.5 * (0.1 + 0.2));  // exactly the mean
  EXPECT_EQ(median({1, kInf, kInf}), kInf);
  EXPECT_EQ(median({1, 2, kInf, kInf}), kInf);  // falls between a success and a failure
  EXPECT_TRUE(std::isnan(median({})));
}

}  // namespace
}  // namespace replan
