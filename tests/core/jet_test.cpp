#include "src/core/jet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

// A composition with every operation of the class (the laws of order n use all but exp and log).
template <class J>
J composition(const J& x) {
  const J c = J(0.3) * x - J(1.0);
  const auto [s, k] = sin_cos(x);
  return s * exp(c) / (J(2.0) + k) + ppow(J(2.0) + k, -0.15) * sigpow(c, 1.7) - abspow(x, 2.0) + log(J(3.0) + s) - -x;
}

template <int K>
void expect_fixed_equals_jet(double x0) {
  const FixedJet<K> f = composition(FixedJet<K>::variable(K, x0));
  const Jet j = composition(Jet::variable(K, x0));
  ASSERT_EQ(j.order(), K);
  for (int k = 0; k <= K; ++k) EXPECT_EQ(f[k], j[k]) << "K = " << K << ", k = " << k << ", x0 = " << x0;
  const FixedJet<K> d = f.derivative_series();
  for (int k = 0; k < K; ++k) EXPECT_EQ(d[k], j.derivative_series()[k]) << k;
  EXPECT_EQ(d[K], 0.0);
}

TEST(Jet, AFixedOrderSeriesHasTheCoefficientsOfTheRunTimeOneBitForBit) {
  for (const double x0 : {-2.1, -0.4, 0.37, 1.9}) {
    expect_fixed_equals_jet<1>(x0);
    expect_fixed_equals_jet<2>(x0);
    expect_fixed_equals_jet<3>(x0);
    expect_fixed_equals_jet<5>(x0);
  }
}

// The value of a series' power is the power of the double-valued laws (upow, src/core/upow.hpp:
// sqrt and products for the paper's exponents), bit for bit: the laws of order n and those of
// order 2 (src/control/sigpow.hpp) compute the same power the same way. Over 2000 values per
// exponent, where pow and the products differ for about a quarter of them at 1.5, -0.5 and 3.
TEST(Jet, ThePowersValueIsTheDoubleLawsPowerBitForBit) {
  for (const double p : {0.5, 1.5, -0.5, 1.0, 2.0, 3.0, -0.15, 0.7}) {
    for (int k = 0; k < 2000; ++k) {
      const double x = 0.01 + 0.005 * k;
      EXPECT_EQ(ppow(FixedJet<1>::variable(1, x), p)[0], upow(x, p)) << "p = " << p << ", x = " << x;
      EXPECT_EQ(sigpow(FixedJet<2>::variable(2, -x), p)[0], -upow(x, p)) << "p = " << p << ", x = " << -x;
    }
  }
}

// The property the laws of order n rest on (src/control/backstepping_n.hpp): coefficient k of a
// composition does not depend on the order the series is carried to.
TEST(Jet, ASeriesCarriedToAHigherOrderHoldsTheLowerOrdersCoefficients) {
  for (const double x0 : {-2.1, 0.37}) {
    const Jet hi = composition(Jet::variable(5, x0));
    for (int K = 0; K < 5; ++K) {
      const Jet lo = composition(Jet::variable(K, x0));
      for (int k = 0; k <= K; ++k) EXPECT_EQ(lo[k], hi[k]) << K << " " << k;
    }
  }
}

TEST(Jet, AMutatedRecurrenceReadingAHigherCoefficientIsCaught) {
  // The twin of the test above: a product that lets a_{k+1} into c_k (a non-causal recurrence)
  // gives a different c_0 at order 1 than at order 0.
  auto twin_square = [](const Jet& a) {
    Jet c = Jet::constant(a.order(), 0.0);
    for (int k = 0; k <= a.order(); ++k) c[k] = a[k] * a[k] + (k + 1 <= a.order() ? a[k + 1] : 0.0);
    return c;
  };
  EXPECT_NE(twin_square(Jet::variable(1, 0.3))[0], twin_square(Jet::variable(0, 0.3))[0]);
  EXPECT_EQ((Jet::variable(1, 0.3) * Jet::variable(1, 0.3))[0], (Jet::variable(0, 0.3) * Jet::variable(0, 0.3))[0]);
}

TEST(Jet, AFixedOrderConstantIsASeriesOfItsOrderAndALowerOrderJetEntersAsItsZeroExtension) {
  const FixedJet<3> c(2.5);
  EXPECT_EQ(c.order(), 3);
  EXPECT_EQ(c[1], 0.0);
  const Jet lo = Jet::variable(1, 0.5), hi = Jet::variable(3, 0.5) * Jet::variable(3, 0.5);
  const Jet sum = lo + hi, zext = lo.with_order(3) + hi;
  ASSERT_EQ(sum.order(), 3);
  for (int k = 0; k <= 3; ++k) EXPECT_EQ(sum[k], zext[k]) << k;
}

TEST(Jet, PowersAtZeroHaveZeroCoefficientsBelowTheExponentAndNoneFromItOn) {
  const Jet t = Jet::variable(4, 0.0);  // the series of a(s) = s
  auto expect = [](const Jet& c, const std::vector<double>& want, const char* what) {
    for (int k = 0; k <= 4; ++k) {
      if (std::isnan(want[static_cast<std::size_t>(k)]))
        EXPECT_TRUE(std::isnan(c[k])) << what << " coefficient " << k << " = " << c[k];
      else
        EXPECT_EQ(c[k], want[static_cast<std::size_t>(k)]) << what << " coefficient " << k;
    }
  };
  const double N = std::nan("");
  // sig^p(s): C^k for k < p, O(|s|^p); an odd integer power is the polynomial s^p.
  expect(sigpow(t, 0.7), {0, N, N, N, N}, "sig^0.7");
  expect(sigpow(t, 2.0), {0, 0, N, N, N}, "sig^2 = s|s|");
  expect(sigpow(t, 2.5), {0, 0, 0, N, N}, "sig^2.5");
  expect(sigpow(t, 1.0), {0, 1, 0, 0, 0}, "sig^1");
  expect(sigpow(t, 3.0), {0, 0, 0, 1, 0}, "sig^3");
  // |s|^p: an even integer power is the polynomial s^p; |s| has no derivative at 0.
  expect(abspow(t, 1.0), {0, N, N, N, N}, "|s|");
  expect(abspow(t, 2.0), {0, 0, 1, 0, 0}, "|s|^2");
  expect(abspow(t, 3.0), {0, 0, 0, N, N}, "|s|^3");
  // a^p of a >= 0 near 0 (the one-sided series for a = s); a = s^2 gives |s|^3, whose
  // coefficient of order 2 (0) the jet does not find: NaN, not a wrong number.
  expect(ppow(t * t, 1.5), {0, 0, N, N, N}, "(s^2)^1.5");
  expect(ppow(t, 1.5), {0, 0, N, N, N}, "s^1.5");
  expect(ppow(t, 2.0), {0, 0, 1, 0, 0}, "s^2");
}

}  // namespace
}  // namespace ftaudit
