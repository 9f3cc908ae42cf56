#include "src/control/barrier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using ftaudit::sim::Barrier;

TEST(Barrier, OmegaAndVMatchTheirClosedFormsOnBothSides) {
  const Barrier b{0.7, 1.3, 1};
  // e > 0 uses kb, e <= 0 uses ka (q(e) of eq. 29).
  EXPECT_DOUBLE_EQ(b.Omega(0.5), 1.0 / (1.3 * 1.3 - 0.25));
  EXPECT_DOUBLE_EQ(b.Omega(-0.5), 1.0 / (0.7 * 0.7 - 0.25));
  EXPECT_DOUBLE_EQ(b.V(0.5), 0.5 * std::log(1.69 / (1.69 - 0.25)));
  EXPECT_DOUBLE_EQ(b.V(-0.5), 0.5 * std::log(0.49 / (0.49 - 0.25)));
  EXPECT_EQ(b.V(0.0), 0.0);
  const Barrier b2{2.0, 3.0, 2};  // r = 2: exponents 2r = 4
  EXPECT_DOUBLE_EQ(b2.Omega(1.5), 1.0 / (81.0 - std::pow(1.5, 4)));
  EXPECT_DOUBLE_EQ(b2.V(-1.5), 0.25 * std::log(16.0 / (16.0 - std::pow(1.5, 4))));
}

TEST(Barrier, DerivativeOfVIsOmegaTimesOddPower) {
  std::mt19937_64 rng(7);
  for (int r = 1; r <= 3; ++r) {
    const Barrier b{0.9, 1.4, r};
    std::uniform_real_distribution<double> U(-0.85, 1.35);
    for (int i = 0; i < 200; ++i) {
      const double e = U(rng);
      if (std::fabs(e) < 1e-3) continue;
      const double h = 1e-5;
      const double fd = (-b.V(e + 2 * h) + 8 * b.V(e + h) - 8 * b.V(e - h) + b.V(e - 2 * h)) / (12 * h);
      EXPECT_NEAR(b.dV(e), fd, 1e-7 * (1 + std::fabs(fd))) << "r=" << r << " e=" << e;
    }
  }
}

TEST(Barrier, VBlowsUpAtTheBarrierAndMarginIsSigned) {
  const Barrier b{0.9, 0.9, 1};
  EXPECT_GT(b.V(0.9 - 1e-12), 10.0);
  EXPECT_TRUE(b.inside(0.89));
  EXPECT_FALSE(b.inside(0.9));
  EXPECT_FALSE(b.inside(-0.95));
  EXPECT_NEAR(b.margin(0.5), 0.4, 1e-15);
  EXPECT_LT(b.margin(1.0), 0.0);
  // Both sides: the lower barrier -ka is the nearer one for e < 0 (a one-sided margin misses
  // every violation below).
  EXPECT_NEAR(b.margin(-0.5), 0.4, 1e-15);
  EXPECT_LT(b.margin(-1.0), 0.0);
  const Barrier a{0.3, 2.0, 1};
  EXPECT_NEAR(a.margin(-0.1), 0.2, 1e-15);
  EXPECT_NEAR(a.margin(1.5), 0.5, 1e-15);
}
