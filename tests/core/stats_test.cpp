// src/core/stats.hpp: percentiles (Hyndman-Fan type 7) and enter-and-stay times.
#include "src/core/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace ftaudit;

TEST(Stats, PercentileSortedInterpolatesLinearlyBetweenOrderStatistics) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile_sorted(x, 0.05), 1.15);  // pos = 0.15
  EXPECT_DOUBLE_EQ(percentile_sorted({7.0}, 0.3), 7.0);
}

TEST(Stats, PercentileSortedTakesTheLowerNeighbourBelowAnInfiniteOne) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(percentile_sorted({1.0, inf}, 0.5), 1.0);
  EXPECT_TRUE(std::isinf(percentile_sorted({1.0, inf}, 1.0)));
}

TEST(Stats, PercentileSortsAndDropsNaN) {
  EXPECT_DOUBLE_EQ(percentile({4, std::nan(""), 1, 3, 2}, 0.5), 2.5);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
  EXPECT_TRUE(std::isnan(percentile({std::nan("")}, 0.5)));
}

TEST(Stats, EnterAndStayIsTheFirstTimeAfterTheLastExcursion) {
  const std::vector<double> t = {0, 1, 2, 3, 4};
  EXPECT_EQ(enter_and_stay(t, {5, 0.5, 2, 0.5, 0.1}, 1.0), 3.0);
  EXPECT_EQ(enter_and_stay(t, {0, 0, 0, 0, 0}, 1.0), 0.0);            // inside from the start
  EXPECT_EQ(enter_and_stay(t, {5, 5, 5, 5, 1.0}, 1.0), 4.0);          // == level counts as inside
  EXPECT_FALSE(enter_and_stay(t, {0, 0, 0, 0, 2}, 1.0).has_value());  // ends outside
  EXPECT_FALSE(enter_and_stay({}, {}, 1.0).has_value());
}
