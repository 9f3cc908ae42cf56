// The over-initial-states protocol (montecarlo/compare_sweep.hpp): the Wilson interval (the
// sweep end to end: tests/montecarlo/compare_cli_test.cpp).
#include "montecarlo/compare_sweep.hpp"

#include <gtest/gtest.h>

#include "src/core/error.hpp"

using namespace ftaudit::montecarlo;

TEST(CompareSweep, WilsonIntervalOfKnownCounts) {
  // 8 of 10: the Wilson score interval (z = 1.96) is [0.490, 0.943].
  const auto [lo, hi] = wilson95(8, 10);
  EXPECT_NEAR(lo, 0.4902, 1e-4);
  EXPECT_NEAR(hi, 0.9433, 1e-4);
  const auto [lo0, hi0] = wilson95(0, 5);
  EXPECT_EQ(lo0, 0.0);  // exactly
  EXPECT_GT(hi0, 0.0);
  const auto [lo1, hi1] = wilson95(5, 5);
  EXPECT_LT(lo1, 1.0);
  EXPECT_EQ(hi1, 1.0);
}

TEST(CompareSweep, RefusesBadSettingsNamingTheField) {
  SweepCompareConfig c;
  c.n = 0;
  EXPECT_THROW(check_sweep_compare_config(c), ftaudit::InvalidParameter);
  c.n = 4;
  c.margin = 1.0;
  EXPECT_THROW(check_sweep_compare_config(c), ftaudit::InvalidParameter);
}
