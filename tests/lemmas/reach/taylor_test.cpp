// Tests of the interval Taylor arithmetic (lemmas/reach/taylor.hpp, coefficients.hpp) and of the
// decimal-constant hook (lemmas/reach/literal.hpp): the series of exp, sin, cos, tanh, sqrt,
// 1/(1 - s), (1 + s)^5 contain their exact coefficients (256-bit MPFR ratios) and are at most a
// few ulps wide; over interval arguments they contain the series at points of the argument;
// forward-mode gradients over intervals contain the exact derivatives; the double instantiation
// of the shared formulas is unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lemmas/interval/mpfr_ref.hpp"
#include "lemmas/reach/literal.hpp"
#include "lemmas/reach/taylor.hpp"
#include "src/core/jet.hpp"
#include "src/model/example_formulas.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace ref = ftaudit::lemmas::ref;
using ftaudit::lemmas::reach::Grad;
using ia::Interval;
using TI = ftaudit::lemmas::reach::Taylor<Interval>;

namespace {

constexpr int kOrder = 12;

long factorial(int k) {
  long f = 1;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

void expect_coefficients(const char* name, const TI& a, const std::vector<std::pair<long, long>>& exact) {
  for (std::size_t k = 0; k < exact.size(); ++k) {
    const Interval c = a[static_cast<int>(k)];
    EXPECT_TRUE(ref::contains(c, ref::ratio(exact[k].first, exact[k].second)))
        << name << " coefficient " << k << " " << ia::to_string(c);
    EXPECT_LE(ia::width_ulps(c), 16u) << name << " coefficient " << k << " " << ia::to_string(c);
  }
}

}  // namespace

TEST(IntervalTaylor, ElementarySeriesContainTheirExactCoefficients) {
  const TI s = TI::variable(kOrder, Interval(0.0));
  std::vector<std::pair<long, long>> e, sn, cs;
  for (int k = 0; k <= kOrder; ++k) {
    e.emplace_back(1, factorial(k));
    sn.emplace_back(k % 2 ? (k % 4 == 1 ? 1 : -1) : 0, factorial(k));
    cs.emplace_back(k % 2 ? 0 : (k % 4 == 0 ? 1 : -1), factorial(k));
  }
  expect_coefficients("exp", exp(s), e);
  expect_coefficients("sin", sin(s), sn);
  expect_coefficients("cos", cos(s), cs);
  expect_coefficients("tanh", tanh(s),
                      {{0, 1}, {1, 1}, {0, 1}, {-1, 3}, {0, 1}, {2, 15}, {0, 1}, {-17, 315}, {0, 1}, {62, 2835}});
  const TI one_plus = TI(1.0) + s;
  expect_coefficients("sqrt", sqrt(one_plus), {{1, 1}, {1, 2}, {-1, 8}, {1, 16}, {-5, 128}, {7, 256}, {-21, 1024}});
  expect_coefficients("1/(1-s)", TI(1.0) / (TI(1.0) - s), std::vector<std::pair<long, long>>(kOrder + 1, {1, 1}));
  expect_coefficients("(1+s)^5", powi(one_plus, 5), {{1, 1}, {5, 1}, {10, 1}, {10, 1}, {5, 1}, {1, 1}, {0, 1}});
  expect_coefficients("(1+s)^-1", powi(one_plus, -1), {{1, 1}, {-1, 1}, {1, 1}, {-1, 1}, {1, 1}});
}

TEST(IntervalTaylor, SeriesOverAnIntervalContainTheSeriesAtItsPoints) {
  // f(a) = sin(a) exp(a) / (2 + cos(a)) - 3 a^3 along a = a0 + s (Jet has no tanh, sqrt:
  // those are checked against their exact series above)
  auto f = [](const auto& a, auto two, auto three) {
    using std::cos;
    using std::exp;
    using std::sin;
    return sin(a) * exp(a) / (two + cos(a)) - three * (a * a * a);
  };
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> u(-1.5, 1.5), w(0.0, 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    const double lo = u(g), hi = lo + w(g);
    const TI box = f(TI::variable(8, Interval(lo, hi)), TI(2.0), TI(3.0));
    for (double x : {lo, (lo + hi) / 2, hi}) {
      const ftaudit::Jet j = f(ftaudit::Jet::variable(8, x), ftaudit::Jet(2.0), ftaudit::Jet(3.0));
      const TI p = f(TI::variable(8, Interval(x)), TI(2.0), TI(3.0));
      for (int k = 0; k <= 8; ++k) {
        // the double Jet agrees with the thin enclosure to rounding, and the box contains both
        EXPECT_NEAR(j[k], ia::median(p[k]), 1e-12 * (1.0 + std::abs(j[k]))) << trial << " k=" << k;
        EXPECT_TRUE(ia::subset(p[k], box[k])) << trial << " k=" << k;
        EXPECT_LE(ia::width(p[k]), 1e-13 * (1.0 + std::abs(j[k]))) << trial << " k=" << k;
      }
    }
  }
}

TEST(IntervalTaylor, GradientsOverIntervalsContainExactDerivatives) {
  // d/dx [sin(x) exp(x)] = (sin x + cos x) exp x, against 256-bit MPFR
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double x = u(g);
    const Grad<1> a = Grad<1>::seed(Interval(x), 0);
    const Grad<1> y = ftaudit::lemmas::reach::coef::sin(a) * ftaudit::lemmas::reach::coef::exp(a);
    ref::Real s = ref::sin(x), c = ref::cos(x), e = ref::exp(x), d;
    mpfr_add(d.get(), s.get(), c.get(), MPFR_RNDN);
    mpfr_mul(d.get(), d.get(), e.get(), MPFR_RNDN);
    EXPECT_TRUE(ref::contains(y.d[0], d)) << x;
    // width relative to the terms' scale e^x (sin x + cos x cancels near its zeros)
    EXPECT_LE(ia::width(y.d[0]), 4e-15 * e.to_double()) << x;  // ~16 ulp of e^x
  }
}

TEST(IntervalTaylor, DecimalConstantsOfTheSharedFormulasAreEnclosedForIntervalsOnly) {
  using ftaudit::Literal;
  const Interval c = FTAUDIT_DECIMAL(Interval, 0.1);
  EXPECT_TRUE(ref::contains(c, ref::decimal("0.1")));
  EXPECT_EQ(ia::width_ulps(c), 1u);
  EXPECT_TRUE(ia::in(0.1, c));  // the simulator's double is one end: both plants are inside
  const double d = FTAUDIT_DECIMAL(double, 0.1);
  EXPECT_EQ(d, 0.1);
  // f1 of the numerical example on doubles: bit for bit s + 0.1 c
  volatile double v_s = 0.3, v_c = 0.7;
  const double vs = v_s, vc = v_c;
  EXPECT_EQ(ftaudit::sim::formulas::f1_numerical<double>(vs, vc), vs + 0.1 * vc);
  // ... and on intervals it contains the exact sin x + 1/10 cos x at x = 0.25
  const TI x = TI::variable(3, Interval(0.25));
  const TI f1 = ftaudit::sim::formulas::f1_numerical<TI>(sin(x), cos(x));
  ref::Real s = ref::sin(0.25), co = ref::cos(0.25), r;
  mpfr_div_ui(r.get(), co.get(), 10, MPFR_RNDN);
  mpfr_add(r.get(), r.get(), s.get(), MPFR_RNDN);
  EXPECT_TRUE(ref::contains(f1[0], r));
}
