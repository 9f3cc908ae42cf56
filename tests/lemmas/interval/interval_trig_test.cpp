// Tests of ia::sin and ia::cos (lemmas/interval/interval.hpp): containment of 256-bit MPFR
// values at random points and over random intervals (the range over an interval is checked at
// its ends, at interior points and at the extrema sin, cos reach inside it), and the width on
// both sides: a point enclosure is at most 1 ulp wide, an interval enclosure exceeds the exact
// range by at most 1 ulp at each end.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lemmas/interval/interval.hpp"
#include "lemmas/interval/mpfr_ref.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace ref = ftaudit::lemmas::ref;
using ia::Interval;

namespace {

double below(double v) {
  return std::nextafter(v, -HUGE_VAL);
}
double above(double v) {
  return std::nextafter(v, HUGE_VAL);
}

template <class Enc, class Ref>
void check(const char* name, Enc enc, Ref reference, double max_phase, double min_phase) {
  std::mt19937_64 g(20251217);
  std::uniform_real_distribution<double> mid(-50.0, 50.0);
  std::uniform_real_distribution<double> expo(-12.0, 1.0);
  int failures = 0;
  for (int i = 0; i < 20000 && failures < 5; ++i) {
    const double x = i % 3 == 0 ? std::pow(10.0, expo(g)) * (i % 2 ? -1.0 : 1.0) : mid(g);
    const Interval e = enc(Interval(x));
    if (!ref::contains(e, reference(x)) || ia::width_ulps(e) > 1) {
      ++failures;
      ADD_FAILURE() << name << "(" << x << ") = " << reference(x).str() << " not in " << ia::to_string(e);
    }
    const double w = std::pow(10.0, expo(g)) * 4.0;
    const double lo = x, hi = x + w;
    const Interval ew = enc(Interval(lo, hi));
    double rmin = std::min(reference(lo).to_double(), reference(hi).to_double());
    double rmax = std::max(reference(lo).to_double(), reference(hi).to_double());
    // the extrema reached inside: 2 pi (k + c) in (lo, hi)
    for (double c : {max_phase, min_phase}) {
      const double two_pi = 2.0 * M_PI;
      for (double k = std::floor(lo / two_pi - c) - 1; k <= std::ceil(hi / two_pi - c) + 1; k += 1.0) {
        const double p = two_pi * (k + c);
        if (p > lo + 1e-9 && p < hi - 1e-9) {
          if (c == max_phase)
            rmax = 1.0;
          else
            rmin = -1.0;
        }
      }
    }
    for (int j = 0; j <= 8; ++j) {
      const double p = lo + (hi - lo) * j / 8.0;
      if (p > hi) continue;
      if (!ref::contains(ew, reference(p))) {
        ++failures;
        ADD_FAILURE() << name << " over [" << lo << ", " << hi << "] misses the value at " << p;
      }
    }
    // width, the other side: at most ~1 ulp (plus the doubles' rounding of the sampled range)
    if (ew.lower() < below(below(rmin)) || ew.upper() > above(above(rmax))) {
      ++failures;
      ADD_FAILURE() << name << " over [" << lo << ", " << hi << "] = " << ia::to_string(ew) << " is wider than ["
                    << rmin << ", " << rmax << "] by more than 2 ulp";
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace

TEST(IntervalTrig, SinEnclosesMpfr256PointsAndRangesTightly) {
  check(
      "sin", [](const Interval& x) { return ia::sin(x); }, [](double x) { return ref::sin(x); }, 0.25, 0.75);
}

TEST(IntervalTrig, CosEnclosesMpfr256PointsAndRangesTightly) {
  check(
      "cos", [](const Interval& x) { return ia::cos(x); }, [](double x) { return ref::cos(x); }, 0.0, 0.5);
}

TEST(IntervalTrig, ExtremaInsideAndFullPeriods) {
  const Interval half_pi = ia::pi() / Interval(2.0);
  EXPECT_EQ(ia::sin(Interval(1.0, 2.0)).upper(), 1.0);      // pi/2 inside
  EXPECT_EQ(ia::cos(Interval(3.0, 3.5)).lower(), -1.0);     // pi inside
  EXPECT_EQ(ia::cos(Interval(-0.5, 0.5)).upper(), 1.0);     // 0 inside
  EXPECT_LT(ia::sin(Interval(0.0, 1.0)).upper(), 0.85);     // no maximiser inside
  EXPECT_GT(ia::sin(Interval(0.0, 1.0)).lower(), -1e-300);  // sin 0 = 0 exactly
  const Interval full = ia::sin(Interval(0.0, 7.0));
  EXPECT_EQ(full.lower(), -1.0);
  EXPECT_EQ(full.upper(), 1.0);
  const Interval unbounded = ia::cos(Interval(0.0, HUGE_VAL));
  EXPECT_EQ(unbounded.lower(), -1.0);
  EXPECT_EQ(unbounded.upper(), 1.0);
  // sin(pi/2) over the enclosure of pi/2 contains 1 and is not wider than 1 ulp below it
  const Interval s = ia::sin(half_pi);
  EXPECT_EQ(s.upper(), 1.0);
  EXPECT_GE(s.lower(), below(1.0));
  // large arguments: still an enclosure (checked against MPFR)
  for (double x : {1e6, 12345678.9, 1e15, -3e17}) {
    EXPECT_TRUE(ref::contains(ia::sin(Interval(x)), ref::sin(x))) << x;
    EXPECT_TRUE(ref::contains(ia::cos(Interval(x)), ref::cos(x))) << x;
  }
}
