// Spill (montecarlo/spill.hpp): insertion order across the memory/file boundary, exact order
// statistics, and type-7 percentiles equal to ftaudit::percentile's, for every buffer size.
#include "montecarlo/spill.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "src/core/stats.hpp"

namespace mc = ftaudit::montecarlo;

namespace {
/// Doubles with the awkward cases: duplicates, +-0, +-inf, NaN, subnormals, wide exponents.
std::vector<double> awkward_values(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v;
  for (std::size_t k = 0; k < n; ++k) {
    switch (g() % 10) {
      case 0:
        v.push_back(std::nan(""));
        break;
      case 1:
        v.push_back(g() % 2 ? HUGE_VAL : -HUGE_VAL);
        break;
      case 2:
        v.push_back(g() % 2 ? 0.0 : 0.5);
        break;
      case 3:
        v.push_back(4.9e-324 * static_cast<double>(g() % 5));
        break;
      default:
        v.push_back(u(g) * std::pow(10.0, static_cast<double>(g() % 40) - 20));
        break;
    }
  }
  return v;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}
}  // namespace

TEST(Spill, ReadsBackEveryTupleInInsertionOrderAcrossTheFileBoundary) {
  for (std::size_t buffer : {1U, 3U, 64U, 100000U}) {
    mc::Spill<2> s("", buffer);
    for (int k = 0; k < 1000; ++k) s.push({double(k), -double(k)});
    EXPECT_EQ(s.spilled(), buffer < 1000) << buffer;
    int next = 0;
    s.for_each([&](const double* t) {
      EXPECT_EQ(t[0], next);
      EXPECT_EQ(t[1], -next);
      ++next;
    });
    EXPECT_EQ(next, 1000);
  }
}

TEST(Spill, OrderStatisticsAreTheSortedValuesWithoutNaN) {
  const auto v = awkward_values(3000, 7);
  std::vector<double> sorted;
  for (double x : v)
    if (!std::isnan(x)) sorted.push_back(x);
  std::sort(sorted.begin(), sorted.end());
  mc::Spill<1> s("", 257);
  for (double x : v) s.push({x});
  ASSERT_EQ(s.count(), sorted.size());
  for (std::uint64_t k = 0; k < sorted.size(); k += 37)
    EXPECT_EQ(s.order_statistic(k), sorted[k]) << k;  // == : -0 and +0 compare equal, as in the sort
  EXPECT_EQ(s.order_statistic(sorted.size() - 1), sorted.back());
}

TEST(Spill, PercentilesEqualTheInMemoryPercentileBitForBit) {
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    // No signed zeros here: the sort may order -0 and +0 either way, the radix order is fixed.
    auto v = awkward_values(2000 + seed, seed);
    for (double& x : v)
      if (x == 0.0) x = 0.0;
    for (std::size_t buffer : {1U, 5U, 1U << 16}) {
      mc::Spill<1> s("", buffer);
      for (double x : v) s.push({x});
      for (double q : {0.0, 0.05, 0.25, 0.5, 0.95, 0.999, 1.0, 1.0 / 3.0})
        EXPECT_TRUE(same_bits(s.percentile(q), ftaudit::percentile(v, q)))
            << "seed " << seed << " buffer " << buffer << " q " << q << ": " << s.percentile(q) << " vs "
            << ftaudit::percentile(v, q);
    }
  }
  mc::Spill<1> empty;
  EXPECT_TRUE(std::isnan(empty.percentile(0.5)));
}

TEST(Spill, TheOrderKeyIsMonotoneAndInvertible) {
  const double xs[] = {-HUGE_VAL, -1e300, -1.0, -4.9e-324, -0.0, 0.0, 4.9e-324, 1.0, 1e300, HUGE_VAL};
  for (std::size_t k = 0; k + 1 < std::size(xs); ++k) {
    EXPECT_LT(mc::detail::order_key(xs[k]), mc::detail::order_key(xs[k + 1])) << xs[k];
    EXPECT_TRUE(same_bits(mc::detail::from_order_key(mc::detail::order_key(xs[k])), xs[k]));
  }
}
