// Tests of the certified loop's FTDO step (lemmas/reach/observer_enclosure.hpp): from point
// values d~(t) of either sign, over the loop's step h = Ts / 1000 and over longer steps, the
// enclosure contains a reference solution of d~' = d'(t) - kd phi(d~) (classical RK4 in long
// double with 2000 substeps) and is narrow: at most 200 h^2 wide from |d~| >= 0.01, at most h / 2
// nearer 0 (where phi is not Lipschitz and d~ may change sign within the step); from a box it
// contains the reference from the box's ends. The twin: kd moved by 1e-3 relative, whose
// enclosures of h = 1e-4 steps from |d~| in [0.1, 1] miss the reference.
#include "lemmas/reach/observer_enclosure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/scenario/scenario.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace cl = ftaudit::lemmas::reach::closed_loop;
namespace sim = ftaudit::sim;
using I = ia::Interval;

namespace {

bool in(long double x, const I& X) {
  return static_cast<long double>(X.lower()) <= x && x <= static_cast<long double>(X.upper());
}

/// A double in long double, exactly.
long double wide(double x) {
  return static_cast<long double>(x);
}

/// d~(t + h) from d~(t) = y by RK4 in long double (the scenario's doubles as parameters).
long double reference(const sim::Scenario& s, double y0, double t0, double h0) {
  const auto& o = s.observer;
  const auto& d = s.disturbance;
  const long double J = s.example == sim::Example::robot_arm ? wide(s.plant.J) : 1.0L;
  const long double a1 = wide(d.a1), w1 = wide(d.w1), a2 = wide(d.a2), w2 = wide(d.w2);
  const long double kd = wide(o.kd), c1 = wide(o.c1), c2 = wide(o.c2), iota = wide(o.iota), vs = wide(o.varsigma);
  auto sig = [](long double v, long double p) {
    return v == 0.0L ? 0.0L : (v > 0.0L ? 1.0L : -1.0L) * std::pow(std::fabs(v), p);
  };
  auto f = [&](long double tt, long double v) {
    const long double dd = (a1 * w1 * std::cos(w1 * tt) - a2 * w2 * std::sin(w2 * tt)) / J;
    return dd - kd * (c1 * sig(v, iota) + c2 * sig(v, vs));
  };
  constexpr int kSub = 2000;
  long double y = wide(y0), t = wide(t0);
  const long double k = wide(h0) / kSub;
  for (int i = 0; i < kSub; ++i) {
    const long double k1 = f(t, y), k2 = f(t + k / 2, y + k / 2 * k1), k3 = f(t + k / 2, y + k / 2 * k2),
                      k4 = f(t + k, y + k * k3);
    y += k / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += k;
  }
  return y;
}

}  // namespace

TEST(ObserverEnclosure, OneStepFromAPointContainsTheReferenceAndIsNarrow) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    const sim::Scenario s = sim::default_scenario(ex);
    const cl::Params P = cl::make_params(s);
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> mag(-6.0, 0.0), tt(0.0, 20.0);
    for (const double h : {1e-5, 1e-4, 1e-3})
      for (int k = 0; k < 100; ++k) {
        const double y = (k % 2 ? -1.0 : 1.0) * std::pow(10.0, mag(gen)), t = tt(gen);
        const I Y = cl::observer_step(P, I(y), I(t), I(h));
        const long double want = reference(s, y, t, h);
        ASSERT_TRUE(in(want, Y)) << sim::to_string(ex) << ": from d~ = " << y << " at t = " << t << " over " << h
                                 << ": [" << Y.lower() << ", " << Y.upper() << "] vs " << static_cast<double>(want);
        // a first-order step with a second-order remainder kd phi'(Y) G(Y) h^2 / 2, where phi' is
        // unbounded at 0: O(h^2) away from 0, O(h) near it
        const double bound = std::fabs(y) >= 0.01 ? 200.0 * h * h : 0.5 * h;
        EXPECT_LE(ia::width(Y), bound) << sim::to_string(ex) << ": from d~ = " << y << " over " << h;
      }
  }
}

TEST(ObserverEnclosure, OneStepFromABoxContainsTheReferenceFromItsEnds) {
  const sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  const cl::Params P = cl::make_params(s);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> y0(-0.5, 0.5), tt(0.0, 20.0);
  for (int k = 0; k < 100; ++k) {
    const double a = y0(gen), t = tt(gen), h = 1e-4, w = 1e-3;
    const I Y = cl::observer_step(P, I(a, a + w), I(t), I(h));
    for (const double y : {a, a + w / 2, a + w})
      ASSERT_TRUE(in(reference(s, y, t, h), Y)) << "from d~ = " << y << " at t = " << t;
  }
}

TEST(ObserverEnclosure, TwinAGainMovedBy1e3RelativeMissesTheReference) {
  const sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  sim::Scenario moved = s;
  moved.observer.kd = s.observer.kd * (1.0 + 1e-3);
  const cl::Params P = cl::make_params(moved);
  std::mt19937_64 gen(9);
  std::uniform_real_distribution<double> y0(0.1, 1.0), tt(0.0, 20.0);
  int missed = 0;
  for (int k = 0; k < 100; ++k) {
    const double y = (k % 2 ? -1.0 : 1.0) * y0(gen), t = tt(gen), h = 1e-4;
    missed += in(reference(s, y, t, h), cl::observer_step(P, I(y), I(t), I(h))) ? 0 : 1;
  }
  EXPECT_GT(missed, 90);
}
