// The fixed-time ESO (src/control/fteso.hpp): exponents, gains, the observer's equations.
#include "src/control/fteso.hpp"

#include <gtest/gtest.h>

using namespace ftaudit::sim;

TEST(Fteso, ExponentsAndGains) {
  BaselineParams p;
  p.eso_alpha = 0.8, p.eso_gamma = 1.2, p.eso_omega = 10.0;
  const FixedTimeEso o = FixedTimeEso::from(p);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_DOUBLE_EQ(o.alpha[static_cast<std::size_t>(i - 1)], i * 0.8 - (i - 1));
    EXPECT_DOUBLE_EQ(o.gamma[static_cast<std::size_t>(i - 1)], i * 1.2 - (i - 1));
  }
  EXPECT_DOUBLE_EQ(o.k[0], 30.0);
  EXPECT_DOUBLE_EQ(o.k[1], 300.0);
  EXPECT_DOUBLE_EQ(o.k[2], 1000.0);
}

TEST(Fteso, CopiesTheModelAtZeroOutputErrorAndCorrectsWithBothPowers) {
  const FixedTimeEso o = FixedTimeEso::from(BaselineParams{});
  const double z[3] = {0.5, 0.2, -0.1};
  double dz[3];
  o.rhs(z, 0.5, 0.3, 1.5, 2.0, dz);  // eps = 0
  EXPECT_DOUBLE_EQ(dz[0], 0.3 + 1.5 * 2.0 + 0.2);
  EXPECT_DOUBLE_EQ(dz[1], -0.1);
  EXPECT_DOUBLE_EQ(dz[2], 0.0);
  o.rhs(z, 0.5 - 0.25, 0.3, 1.5, 2.0, dz);  // eps = -0.25
  for (std::size_t i = 0; i < 3; ++i) {
    const double phi = -(std::pow(0.25, o.alpha[i]) + std::pow(0.25, o.gamma[i]));
    const double base = i == 0 ? 0.3 + 3.0 + 0.2 : (i == 1 ? -0.1 : 0.0);
    EXPECT_NEAR(dz[i], base + o.k[i] * phi, 1e-12 * (1.0 + std::fabs(dz[i])));
  }
}
