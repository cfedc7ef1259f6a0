#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "aerie/experiment/aggregate.hpp"

namespace aerie::experiment {
namespace {

TEST(Aggregate, MatchesAHandCalculation) {
  // 1, 2, 3, 4: mean 2.5; sd = sqrt(5/3) = 1.290994; t(0.975, 3) = 3.1824;
  // half width = 3.1824 * 1.290994 / 2 = 2.054232.
  const std::vector<double> v{4, 1, 3, 2};
  const Aggregate a = aggregate(v);
  EXPECT_EQ(a.n, 4U);
  EXPECT_DOUBLE_EQ(a.mean, 2.5);
  EXPECT_NEAR(a.sd, 1.2909944, 1e-6);
  EXPECT_DOUBLE_EQ(a.min, 1.0);
  EXPECT_DOUBLE_EQ(a.max, 4.0);
  EXPECT_NEAR(a.ci95_low, 2.5 - 2.054232, 1e-5);
  EXPECT_NEAR(a.ci95_high, 2.5 + 2.054232, 1e-5);
}

TEST(Aggregate, LeavesOutValuesThatAreNotFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> v{nan, 10.0, 14.0};
  const Aggregate a = aggregate(v);
  EXPECT_EQ(a.n, 2U);
  EXPECT_DOUBLE_EQ(a.mean, 12.0);
  EXPECT_NEAR(a.sd, std::sqrt(8.0), 1e-12);
  // t(0.975, 1) = 12.7062: half width 12.7062 * 2.828427 / 1.414214 = 25.4124.
  EXPECT_NEAR(a.ci95_high - a.mean, 25.4124, 1e-4);
  const Aggregate one = aggregate(std::vector<double>{7.0});
  EXPECT_EQ(one.n, 1U);
  EXPECT_DOUBLE_EQ(one.sd, 0.0);
  EXPECT_DOUBLE_EQ(one.ci95_low, 7.0);
  EXPECT_EQ(aggregate(std::vector<double>{nan}).n, 0U);
}

TEST(Aggregate, TQuantileJoinsTheNormalSmoothly) {
  EXPECT_DOUBLE_EQ(t_quantile_975(1), 12.7062);
  EXPECT_DOUBLE_EQ(t_quantile_975(30), 2.0423);
  // Published values: t(0.975, 40) = 2.0211, 60: 2.0003, 120: 1.9799.
  EXPECT_NEAR(t_quantile_975(40), 2.0211, 1e-4);
  EXPECT_NEAR(t_quantile_975(60), 2.0003, 1e-4);
  EXPECT_NEAR(t_quantile_975(120), 1.9799, 1e-4);
  EXPECT_NEAR(t_quantile_975(31), 2.0395, 1e-4);
}

}  // namespace
}  // namespace aerie::experiment
