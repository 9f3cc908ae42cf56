// Tests of lemmas/interval/interval.hpp: outward rounding, enclosures against
// 256-bit MPFR values at 1e5 random points per function, widths in ulps,
// enclosed constants and domain policies.
#include "lemmas/interval/interval.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <random>
#include <stdexcept>

#include "lemmas/interval/mpfr_ref.hpp"
#include "src/core/error.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace ref = ftaudit::lemmas::ref;
using ia::Interval;

namespace {

constexpr int kPoints = 100000;

/// Checks that the enclosure of f at the point x contains the reference value
/// and is at most one ulp wide; and that the enclosure over [x, x'] contains
/// the reference values at both ends and at an interior point and is no wider
/// than the point enclosures at its ends (so at most 1 ulp outside the range).
template <class Enc, class Ref>
void check_function(const char* name, Enc enc, Ref reference, const std::vector<double>& xs,
                    unsigned long long max_point_ulps) {
  int failures = 0;
  for (std::size_t i = 0; i + 1 < xs.size() && failures < 5; ++i) {
    const double x = xs[i];
    const Interval e = enc(Interval(x));
    const ref::Real r = reference(x);
    if (!ref::contains(e, r) || ia::width_ulps(e) > max_point_ulps) {
      ++failures;
      ADD_FAILURE() << name << "(" << x << ") = " << r.str() << " not in " << ia::to_string(e) << " or wider than "
                    << max_point_ulps << " ulp";
    }
    const double lo = std::min(x, xs[i + 1]), hi = std::max(x, xs[i + 1]);
    const double mid = lo + (hi - lo) / 2;
    const Interval ew = enc(Interval(lo, hi));
    // Monotone functions: the bounds over [lo, hi] are those at the ends, so
    // each is at most one ulp outside the exact range.
    if (ew.lower() != enc(Interval(lo)).lower() || ew.upper() != enc(Interval(hi)).upper()) {
      ++failures;
      ADD_FAILURE() << name << " over [" << lo << ", " << hi << "] is wider than its end points";
    }
    for (double p : {lo, mid, hi}) {
      if (!ref::contains(ew, reference(p))) {
        ++failures;
        ADD_FAILURE() << name << " over [" << lo << ", " << hi << "] misses the value at " << p;
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

std::vector<double> decades(std::mt19937_64& g, double lo_exp, double hi_exp, bool signed_) {
  std::uniform_real_distribution<double> u(lo_exp, hi_exp);
  std::bernoulli_distribution coin(0.5);
  std::vector<double> v(kPoints);
  for (double& x : v) x = std::pow(10.0, u(g)) * (signed_ && coin(g) ? -1.0 : 1.0);
  return v;
}

}  // namespace

TEST(IntervalCore, OutwardRoundingSelfTestPassesOnThisPlatform) {
  EXPECT_TRUE(ia::outward_rounding_self_test());
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(IntervalCore, ArithmeticStrictlyEnclosesOneThird) {
  volatile double v_three = 3.0;
  const double three = v_three;
  const Interval t = Interval(1.0) / Interval(three);
  EXPECT_LT(t.lower(), t.upper());
  EXPECT_TRUE(ref::contains(t, ref::ratio(1, 3)));
  EXPECT_EQ(ia::width_ulps(t), 1u);
}

TEST(IntervalCore, ExpEnclosesMpfr256AtOneHundredThousandPoints) {
  std::mt19937_64 g(20250231);
  std::uniform_real_distribution<double> u(-745.0, 709.0);
  std::vector<double> xs = decades(g, -300, 2.8, true);
  for (std::size_t i = 0; i < xs.size(); i += 2) xs[i] = u(g);
  check_function(
      "exp", [](const Interval& x) { return ia::exp(x); }, [](double x) { return ref::exp(x); }, xs, 1);
}

TEST(IntervalCore, LogEnclosesMpfr256AtOneHundredThousandPoints) {
  std::mt19937_64 g(7);
  std::vector<double> xs = decades(g, -307, 307, false);
  std::uniform_real_distribution<double> near1(0.5, 2.0);
  for (std::size_t i = 0; i < xs.size(); i += 3) xs[i] = near1(g);
  check_function(
      "log", [](const Interval& x) { return ia::log(x); }, [](double x) { return ref::log(x); }, xs, 1);
}

TEST(IntervalCore, TanhEnclosesMpfr256AtOneHundredThousandPoints) {
  std::mt19937_64 g(11);
  std::vector<double> xs = decades(g, -20, 2.5, true);
  std::uniform_real_distribution<double> mid(-4.0, 4.0);
  for (std::size_t i = 0; i < xs.size(); i += 2) xs[i] = mid(g);
  check_function(
      "tanh", [](const Interval& x) { return ia::tanh(x); }, [](double x) { return ref::tanh(x); }, xs, 1);
}

TEST(IntervalCore, PowEnclosesMpfr256AtOneHundredThousandPoints) {
  std::mt19937_64 g(13);
  std::uniform_real_distribution<double> ue(-30, 30), uy(-12, 12), ub(0.0, 1.0);
  int failures = 0;
  for (int i = 0; i < kPoints && failures < 5; ++i) {
    const double x = i % 4 == 0 ? ub(g) : std::pow(10.0, ue(g));
    const double y = uy(g);
    const Interval e = ia::pow(Interval(x), Interval(y));
    const bool representable = std::fabs(y * std::log10(x)) < 300;  // else [DBL_MAX, inf] or [0, tiny]
    if (!ref::contains(e, ref::pow(x, y)) || (representable && ia::width_ulps(e) > 1)) {
      ++failures;
      ADD_FAILURE() << "pow(" << x << ", " << y << ") not enclosed in " << ia::to_string(e);
    }
    if (i % 10 != 0) continue;
    // A box (every tenth point): corners and interior points.
    const double x2 = x * (1 + ub(g)), y2 = y + ub(g);
    const Interval eb = ia::pow(Interval(x, x2), Interval(y, y2));
    for (double px : {x, x + (x2 - x) / 2, x2}) {
      for (double py : {y, y + (y2 - y) / 3, y2}) {
        if (!ref::contains(eb, ref::pow(px, py))) {
          ++failures;
          ADD_FAILURE() << "pow over box misses (" << px << ", " << py << ")";
        }
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

TEST(IntervalCore, SigPowIsOddAndEnclosesMpfr256) {
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> ux(-5, 5), up(0.05, 4);
  for (int i = 0; i < 20000; ++i) {
    const double x = ux(g), p = up(g);
    const Interval e = ia::sig_pow(Interval(x), Interval(p));
    ASSERT_TRUE(ref::contains(e, ref::sig_pow(x, p))) << x << " " << p;
    const Interval m = ia::sig_pow(Interval(-x), Interval(p));
    EXPECT_EQ(m.lower(), -e.upper());
    const Interval w = ia::sig_pow(Interval(std::min(x, -x / 3), std::max(x, -x / 3)), Interval(p, p + 0.5));
    ASSERT_TRUE(ref::contains(w, ref::sig_pow(x, p)));
    ASSERT_TRUE(ref::contains(w, ref::sig_pow(-x / 3, p + 0.5)));
    ASSERT_TRUE(ref::contains(w, ref::sig_pow(0.0, p)));
  }
}

TEST(IntervalCore, PowiAndSqrtEncloseMpfr256) {
  std::mt19937_64 g(19);
  std::uniform_real_distribution<double> ux(-3, 3);
  for (int i = 0; i < 20000; ++i) {
    const double x = ux(g);
    const int n = i % 9 + 1;
    const Interval e = ia::powi(Interval(x), n);
    ref::Real r(x);
    mpfr_pow_si(r.get(), r.get(), n, MPFR_RNDN);
    ASSERT_TRUE(ref::contains(e, r)) << x << "^" << n;
    const Interval s = ia::sqrt(Interval(std::fabs(x)));
    ref::Real q(std::fabs(x));
    mpfr_sqrt(q.get(), q.get(), MPFR_RNDN);
    ASSERT_TRUE(ref::contains(s, q));
    EXPECT_LE(ia::width_ulps(s), 1u);
  }
}

TEST(IntervalCore, DecimalConstantsAreEnclosedNotRounded) {
  const Interval c = ia::enclose_decimal("0.2785");
  EXPECT_LT(c.lower(), c.upper());
  EXPECT_EQ(ia::width_ulps(c), 1u);
  EXPECT_TRUE(ref::contains(c, ref::decimal("0.2785")));
  const Interval half = ia::enclose_decimal("0.5");
  EXPECT_EQ(half.lower(), 0.5);
  EXPECT_EQ(half.upper(), 0.5);
  EXPECT_TRUE(ref::contains(ia::enclose_decimal("-1.0e-3"), ref::decimal("-1.0e-3")));
  const Interval third = ia::enclose_ratio(1, 3);
  EXPECT_EQ(ia::width_ulps(third), 1u);
  EXPECT_TRUE(ref::contains(third, ref::ratio(1, 3)));
  EXPECT_TRUE(ref::contains(ia::enclose_ratio(-22, 7), ref::ratio(-22, 7)));
  EXPECT_EQ(ia::width_ulps(ia::pi()), 1u);
  EXPECT_LT(ia::pi().lower(), M_PI + 1e-15);
}

TEST(IntervalCore, MalformedDecimalIsInvalidParameter) {
  for (const char* s : {"", "abc", "0.27x", " 1", "inf", "nan", "1e", "0x10"}) {
    EXPECT_THROW((void)ia::enclose_decimal(s), ftaudit::InvalidParameter) << s;
  }
  EXPECT_THROW((void)ia::enclose_ratio(1, 0), ftaudit::InvalidParameter);
}

TEST(IntervalCore, DomainPoliciesAreEnforced) {
  EXPECT_THROW((void)ia::log(Interval(-2.0, 0.0)), std::domain_error);
  const Interval l = ia::log(Interval(0.0, 1.0));
  EXPECT_EQ(l.lower(), -std::numeric_limits<double>::infinity());
  EXPECT_GE(l.upper(), 0.0);
  EXPECT_THROW((void)ia::pow(Interval(-1.0, 1.0), Interval(2.0)), std::domain_error);
  EXPECT_THROW((void)ia::sig_pow(Interval(-1.0, 1.0), Interval(-1.0)), std::domain_error);
  EXPECT_THROW((void)ia::sqrt(Interval(-2.0, -1.0)), std::domain_error);
  EXPECT_THROW((void)Interval(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)Interval(2.0, 1.0), std::runtime_error);
  const Interval p0 = ia::pow(Interval(0.0, 2.0), Interval(0.0, 1.0));
  EXPECT_EQ(p0.lower(), 0.0);
  EXPECT_GE(p0.upper(), 2.0);
  const Interval inf = Interval(std::numeric_limits<double>::infinity());
  EXPECT_THROW((void)ia::checked(Interval(1.0, 2.0) * inf - inf), std::domain_error);
}

TEST(IntervalCore, ExtremeArgumentsGiveValidEnclosures) {
  const double big = 1e300;
  EXPECT_EQ(ia::exp(Interval(big)).upper(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(ia::exp(Interval(-big)).lower(), 0.0);
  EXPECT_GT(ia::exp(Interval(-745.0)).upper(), 0.0);
  EXPECT_TRUE(ref::contains(ia::exp(Interval(-740.0)), ref::exp(-740.0)));
  EXPECT_TRUE(ref::contains(ia::tanh(Interval(1e-310)), ref::tanh(1e-310)));
  const Interval t = ia::tanh(Interval(-big, big));
  EXPECT_GE(t.lower(), -1.0);
  EXPECT_LE(t.upper(), 1.0);
}
