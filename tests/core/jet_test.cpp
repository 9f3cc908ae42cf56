#include "src/core/jet.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ftaudit {
namespace {

// f(x0 + s) for f = sin(x) exp(x) / (1 + x^2) + (2 + cos x)^0.7: coefficient k times k! is the
// k-th derivative, compared with a 6th-order central difference of the (k-1)-th one for k = 1
// and with closed forms where they are short.
TEST(Jet, CoefficientsOfACompositionAreItsTaylorCoefficients) {
  const double x0 = 0.37;
  auto f = [](auto x) { return sin(x) * exp(x) / (decltype(x)(1.0) + x * x) + ppow(decltype(x)(2.0) + cos(x), 0.7); };
  auto fd = [](double x) { return std::sin(x) * std::exp(x) / (1.0 + x * x) + std::pow(2.0 + std::cos(x), 0.7); };
  const Jet y = f(Jet::variable(4, x0));
  EXPECT_DOUBLE_EQ(y.value(), fd(x0));
  const double h = 1e-3;
  const double d1 =
      (fd(x0 + 3 * h) - 9 * fd(x0 + 2 * h) + 45 * fd(x0 + h) - 45 * fd(x0 - h) + 9 * fd(x0 - 2 * h) - fd(x0 - 3 * h)) /
      (60 * h);
  EXPECT_NEAR(y.derivative(1), d1, 1e-10);
  const double d2 = (-fd(x0 + 2 * h) + 16 * fd(x0 + h) - 30 * fd(x0) + 16 * fd(x0 - h) - fd(x0 - 2 * h)) / (12 * h * h);
  EXPECT_NEAR(y.derivative(2), d2, 1e-6);
}

TEST(Jet, ElementaryRecurrencesMatchClosedForms) {
  const Jet t = Jet::variable(5, 0.0);
  const Jet e = exp(t), s = sin(t), c = cos(t), l = log(Jet(1.0) + t);
  double fact = 1.0;
  for (int k = 0; k <= 5; ++k) {
    if (k > 0) fact *= k;
    EXPECT_NEAR(e[k], 1.0 / fact, 1e-15) << k;
    EXPECT_NEAR(s[k], k % 2 == 1 ? ((k / 2) % 2 ? -1.0 : 1.0) / fact : 0.0, 1e-15) << k;
    EXPECT_NEAR(c[k], k % 2 == 0 ? ((k / 2) % 2 ? -1.0 : 1.0) / fact : 0.0, 1e-15) << k;
    if (k > 0) {
      EXPECT_NEAR(l[k], (k % 2 ? 1.0 : -1.0) / k, 1e-15) << k;
    }
  }
  const Jet p = ppow(Jet(1.0) + t, 0.5);  // binomial series of sqrt(1 + t)
  EXPECT_NEAR(p[1], 0.5, 1e-15);
  EXPECT_NEAR(p[2], -0.125, 1e-15);
  EXPECT_NEAR(p[3], 0.0625, 1e-15);
}

TEST(Jet, SigPowersAreOddAndUndefinedBeyondTheValueAtZero) {
  const Jet a = sigpow(Jet::variable(2, -0.5), 0.7), b = sigpow(Jet::variable(2, 0.5), 0.7);
  EXPECT_DOUBLE_EQ(a.value(), -b.value());
  EXPECT_DOUBLE_EQ(a[1], b[1]);  // d/dx sig^p(x) = p |x|^{p-1}, even
  const Jet z = sigpow(Jet::variable(2, 0.0), 0.7);
  EXPECT_EQ(z.value(), 0.0);
  EXPECT_TRUE(std::isnan(z[1]));
}

TEST(Jet, AMutatedRecurrenceIsCaught) {
  // The twin: the product rule without its cross terms gives the wrong second coefficient.
  const Jet x = Jet::variable(2, 0.3);
  const Jet good = x * x;
  Jet twin = Jet::constant(2, 0.0);
  for (int k = 0; k <= 2; ++k) twin[k] = x[k] * x[k];
  EXPECT_DOUBLE_EQ(good[1], 0.6);
  EXPECT_NE(twin[1], good[1]);
}

}  // namespace
}  // namespace ftaudit
