// The FTDO of eq. 18 (src/control/observer.hpp): the literal form's rate and its Lyapunov
// decay (eq. 23), and the implementable form's rates, written here from the paper.
#include "src/control/observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ftaudit::sim;

namespace {
double sig(double s, double p) {
  return s == 0.0 ? 0.0 : std::copysign(std::pow(std::fabs(s), p), s);
}
Observer random_observer(std::mt19937_64& g) {
  std::uniform_real_distribution<double> kd(0.5, 50.0), c(0.1, 5.0), iota(0.05, 0.95), vs(1.05, 3.0), l(0.5, 20.0);
  Observer o;
  o.p.kd = kd(g);
  o.p.c1 = c(g);
  o.p.c2 = c(g);
  o.p.iota = iota(g);
  o.p.varsigma = vs(g);
  o.p.l = l(g);
  return o;
}
}  // namespace

// d_hat' = kd (c1 sig^iota(d~) + c2 sig^varsigma(d~)); with a constant d, V_d = d~^2/2 has
// V_d' = -d~ d_hat' = -kd c1 |d~|^{1+iota} - kd c2 |d~|^{1+varsigma} (eq. 23 with D1 = 0).
TEST(Observer, LiteralRateIsKdTimesEq18sPowerSumAndDecaysVdAsEq23) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const Observer o = random_observer(g);
    const double dt = u(g) * std::pow(10.0, static_cast<double>(g() % 8) - 4);
    const double rate = o.p.kd * (o.p.c1 * sig(dt, o.p.iota) + o.p.c2 * sig(dt, o.p.varsigma));
    EXPECT_NEAR(o.dhat_dot_literal(dt), rate, 1e-12 * (1 + std::fabs(rate))) << "kd " << o.p.kd;
    const double vd_dot = -dt * o.dhat_dot_literal(dt);
    const double eq23 = -o.p.kd * o.p.c1 * std::pow(std::fabs(dt), 1 + o.p.iota) -
                        o.p.kd * o.p.c2 * std::pow(std::fabs(dt), 1 + o.p.varsigma);
    EXPECT_NEAR(vd_dot, eq23, 1e-12 * (1 + std::fabs(eq23)));
  }
}

// z' = f2 + g2 u + d_hat + l phi1(sigma), d_hat' = kd phi2(sigma), phi1 with the halved-plus-one
// exponents (1 + iota)/2, (1 + varsigma)/2.
TEST(Observer, ImplementableRatesAreTheDifferentiatorOfTheDocumentedForm) {
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 500; ++i) {
    const Observer o = random_observer(g);
    const double sigma = u(g), f2_g2u = u(g), dhat = u(g);
    double zdot = 0, dhatdot = 0;
    o.implementable(sigma, f2_g2u, dhat, zdot, dhatdot);
    const double phi1 = o.p.c1 * sig(sigma, 0.5 * (1 + o.p.iota)) + o.p.c2 * sig(sigma, 0.5 * (1 + o.p.varsigma));
    const double phi2 = o.p.c1 * sig(sigma, o.p.iota) + o.p.c2 * sig(sigma, o.p.varsigma);
    EXPECT_NEAR(zdot, f2_g2u + dhat + o.p.l * phi1, 1e-12 * (1 + std::fabs(zdot)));
    EXPECT_NEAR(dhatdot, o.p.kd * phi2, 1e-12 * (1 + std::fabs(dhatdot)));
  }
}
