#include "src/control/sigpow.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/jet.hpp"

namespace ftaudit::sim {
namespace {

// The laws' two derivative types, Dual (order 1) and Jet (order K), give the same value and
// slope of sig^p and |x|^p at x = 0 wherever the slope exists (p >= 1 for sig^p, p > 1 for |x|^p),
// and away from 0 to rounding.
TEST(SigPow, AFirstOrderJetAndADualNumberGiveTheSameSlopeAtZero) {
  for (const double p : {1.0, 1.5, 2.0, 2.5, 3.0}) {
    const Jet j = sigpow(Jet::variable(1, 0.0), p);
    const Dual d = sigpow(Dual{0.0, 1.0}, p);
    EXPECT_EQ(j[0], d.v) << "p = " << p;
    EXPECT_EQ(j[1], d.d) << "p = " << p;
  }
  for (const double p : {0.5, 0.7}) {  // no slope: the jet says NaN, the dual an infinite one
    EXPECT_TRUE(std::isnan(sigpow(Jet::variable(1, 0.0), p)[1])) << "p = " << p;
    EXPECT_TRUE(std::isinf(sigpow(Dual{0.0, 1.0}, p).d)) << "p = " << p;
  }
}

TEST(SigPow, AFirstOrderJetAndADualNumberAgreeAwayFromZero) {
  for (const double x : {-0.8, -1e-3, 2e-4, 0.6})
    for (const double p : {0.5, 0.7, 1.0, 1.5, 2.0}) {
      const Jet j = sigpow(Jet::variable(1, x), p);
      const Dual d = sigpow(Dual{x, 1.0}, p);
      EXPECT_NEAR(j[0], d.v, 4e-16 * std::fabs(d.v)) << "x = " << x << ", p = " << p;
      EXPECT_NEAR(j[1], d.d, 4e-15 * std::fabs(d.d)) << "x = " << x << ", p = " << p;
    }
}

}  // namespace
}  // namespace ftaudit::sim
