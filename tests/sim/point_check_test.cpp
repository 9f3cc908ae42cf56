#include "src/sim/point_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "src/scenario/components.hpp"
#include "tests/sim/mutants.hpp"

namespace ftaudit::sim {
namespace {

Point at(double e1, double e2) {
  Point p{};
  p.t = 2.0;
  p.e = {e1, e2};
  return p;
}

TEST(PointCheck, AcceptsAPointInsideBothBarriers) {
  const PointCheck c(make_law(default_scenario(Example::numerical)));
  const double y[3] = {0.1, 0.0, 0.0};
  EXPECT_FALSE(c.unusable(y, 3, at(0.5, -5.0), false));
}

TEST(PointCheck, RejectsABarrierANonFiniteStateAndANonFiniteControl) {
  const PointCheck c(make_law(default_scenario(Example::numerical)));  // ka1 = kb1 = 0.9, ka2 = kb2 = 6
  const double y[3] = {0.1, 0.0, 0.0};
  const auto b = c.unusable(y, 3, at(0.9, 0.0), false);
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->barrier);
  EXPECT_TRUE(c.unusable(y, 3, at(0.0, -6.0), false)->barrier);
  const double bad[3] = {0.1, std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_FALSE(c.unusable(bad, 3, at(0.0, 0.0), false)->barrier);
  Point p = at(0.0, 0.0);
  p.varpi = std::numeric_limits<double>::infinity();
  const auto u = c.unusable(y, 3, p, false);
  ASSERT_TRUE(u);
  EXPECT_NE(u->message.find("non-finite control"), std::string::npos);
}

TEST(PointCheck, TheUnusableGridPointMutantRejectsOnlyGridPointsAfterOneSecond) {
  const Scenario s = default_scenario(Example::numerical);
  const mutants::UnusableGridPointAfter1s m(make_law(s));
  const double y[3] = {0.1, 0.0, 0.0};
  EXPECT_TRUE(m.unusable(y, 3, at(0.0, 0.0), true));
  EXPECT_FALSE(m.unusable(y, 3, at(0.0, 0.0), false));
}

}  // namespace
}  // namespace ftaudit::sim
