// Tests of the certified loop's FTDO step (lemmas/reach/observer_enclosure.hpp): from point
// values d~(t) of either sign, over the loop's step h = Ts / 1000 and over longer steps, the
// enclosure contains a reference solution of d~' = d'(t) - kd phi(d~) (classical RK4 in long
// double with 2000 substeps) and is narrow: at most 200 h^2 wide from |d~| >= 0.01, at most h / 2
// nearer 0 (where phi is not Lipschitz and d~ may change sign within the step); from a box it
// contains the reference from the box's ends. The twin: kd moved by 1e-3 relative, whose
// enclosures of h = 1e-4 steps from |d~| in [0.1, 1] (log-uniform) miss the reference.
#include "lemmas/reach/observer_enclosure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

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

/// observer_step of P over h from n point values d~ = +-10^m, m uniform in [m_lo, m_hi] (signs
/// alternating; drawn from gen), at times uniform in [0, 20], against the reference of s: how many miss
/// it (and the first), and how many exceed the width bound (200 h^2 from |d~| >= 0.01, h / 2
/// nearer 0: a first-order step with the remainder kd phi'(Y) G(Y) h^2 / 2, phi' unbounded at 0).
struct StepCheck {
  int misses = 0, too_wide = 0;
  std::string first_miss;
};
StepCheck check_steps(const cl::Params& P, const sim::Scenario& s, double h, int n, std::mt19937_64& gen, double m_lo,
                      double m_hi) {
  std::uniform_real_distribution<double> mag(m_lo, m_hi), tt(0.0, 20.0);
  StepCheck c;
  for (int k = 0; k < n; ++k) {
    const double y = (k % 2 ? -1.0 : 1.0) * std::pow(10.0, mag(gen)), t = tt(gen);
    const I Y = cl::observer_step(P, I(y), I(t), I(h));
    const long double want = reference(s, y, t, h);
    if (!in(want, Y) && c.misses++ == 0) {
      std::ostringstream os;
      os << "from d~ = " << y << " at t = " << t << " over " << h << ": [" << Y.lower() << ", " << Y.upper() << "] vs "
         << static_cast<double>(want);
      c.first_miss = os.str();
    }
    c.too_wide += ia::width(Y) <= (std::fabs(y) >= 0.01 ? 200.0 * h * h : 0.5 * h) ? 0 : 1;
  }
  return c;
}

}  // namespace

TEST(ObserverEnclosure, OneStepFromAPointContainsTheReferenceAndIsNarrow) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    const sim::Scenario s = sim::default_scenario(ex);
    std::mt19937_64 gen(3);
    for (const double h : {1e-5, 1e-4, 1e-3}) {
      const StepCheck c = check_steps(cl::make_params(s), s, h, 100, gen, -6.0, 0.0);
      EXPECT_EQ(c.misses, 0) << sim::to_string(ex) << ", first " << c.first_miss;
      EXPECT_EQ(c.too_wide, 0) << sim::to_string(ex) << " over " << h;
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
  std::mt19937_64 gen(9);
  EXPECT_GT(check_steps(cl::make_params(moved), s, 1e-4, 100, gen, -1.0, 0.0).misses, 90);
}
