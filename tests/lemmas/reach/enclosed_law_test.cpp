// Tests of the certified loop's enclosed control law (lemmas/reach/enclosed_law.hpp): at random
// states of both examples, law_at over the point box contains the simulator's e1, e2, u_bar
// (src/control/virtual_law.hpp) and e2' under the held u; thresholds and varpi contain the
// simulator's trigger (src/control/trigger.hpp) for aetm and fixed thresholds; all are narrow at
// a point; over a box they contain the simulator's values at points of the box. The twin: the
// gain k21 moved by 1e-6 relative, whose u_bar enclosure must miss the simulator's.
#include "lemmas/reach/enclosed_law.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>

#include "src/control/trigger.hpp"
#include "src/scenario/components.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace cl = ftaudit::lemmas::reach::closed_loop;
namespace sim = ftaudit::sim;
using I = ia::Interval;

namespace {

bool in(double x, const I& X) {
  return X.lower() <= x && x <= X.upper();
}
double rel_width(const I& X, double x) {
  return ia::width(X) / std::max(1.0, std::fabs(x));
}

/// A state of the simulator's law with e1, e2 inside their barriers and away from 0 by at
/// least `gap` (where sig^p and the barrier's side are decided over a box of that size).
struct Sample {
  double t, x1, x2, u, dhat;
  sim::VirtualLaw::Eval E;
};
template <class Gen>
bool draw(Gen& gen, const sim::VirtualLaw& law, double gap, Sample& out) {
  std::uniform_real_distribution<double> t(0.0, 20.0), e1(-0.85, 0.85), e2(-5.5, 5.5), u(-50.0, 50.0), dh(-1.0, 1.0);
  out.t = t(gen);
  const double a = e1(gen), b = e2(gen);
  if (std::fabs(a) < gap || std::fabs(b) < gap) return false;
  out.x1 = a + std::sin(out.t);
  out.x2 = law.alpha1(out.x1, out.t) + b;
  out.u = u(gen);
  out.dhat = dh(gen);
  out.E = law.eval(out.t, out.x1, out.x2, out.dhat);
  return true;
}

/// The law and trigger of P over point boxes at up to n samples (seed, gap as for draw) of the
/// simulator's law and trigger of s: how many samples, how many miss any of e1, e2, u_bar, e2',
/// rho, h, varpi (and the first miss), and the widest relative width of u_bar, varpi, e2.
struct PointCheck {
  int points = 0, misses = 0;
  std::string first_miss;
  double worst = 0.0;
};
PointCheck check_points(const cl::Params& P, const sim::Scenario& s, int n, std::uint64_t seed, double gap) {
  const sim::VirtualLaw law = sim::make_law(s);
  const sim::Trigger trig{s.trigger, s.control.r};
  std::mt19937_64 gen(seed);
  PointCheck c;
  for (int k = 0; k < 4 * n && c.points < n; ++k) {
    Sample q;
    if (!draw(gen, law, gap, q)) continue;
    ++c.points;
    const cl::Law<I> L = cl::law_at<I>(P, I(q.t), I(q.x1), I(q.x2), I(q.u), I(q.dhat));
    const double e2dot = q.E.f2 + q.E.g2 * q.u + q.dhat - q.E.alpha1_dot;
    const sim::Trigger::Decision D = trig.decide(q.E.e2, e2dot, q.E.ubar, q.u);
    const cl::Thresholds th = cl::thresholds(P, L);
    const I vp = cl::varpi<I>(P, L.e2, L.ubar, th.rho);
    const bool ok = in(q.E.e1, L.e1) && in(q.E.e2, L.e2) && in(q.E.ubar, L.ubar) && in(e2dot, L.e2dot) &&
                    in(D.th.rho, th.rho) && in(D.th.h, th.h) && in(D.varpi, vp);
    if (!ok && c.misses++ == 0) {
      std::ostringstream os;
      os << "at t = " << q.t << ", x = (" << q.x1 << ", " << q.x2 << "), u = " << q.u << ": u_bar [" << L.ubar.lower()
         << ", " << L.ubar.upper() << "] vs " << q.E.ubar << ", varpi [" << vp.lower() << ", " << vp.upper() << "] vs "
         << D.varpi;
      c.first_miss = os.str();
    }
    c.worst = std::max({c.worst, rel_width(L.ubar, q.E.ubar), rel_width(vp, D.varpi), rel_width(L.e2, q.E.e2)});
  }
  return c;
}

}  // namespace

TEST(EnclosedLaw, PointBoxesContainTheSimulatorsLawAndTriggerAndAreNarrow) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm})
    for (const auto mode : {sim::TriggerMode::aetm, sim::TriggerMode::fixed}) {
      sim::Scenario s = sim::default_scenario(ex);
      s.trigger.mode = mode;
      const PointCheck c = check_points(cl::make_params(s), s, 1000, 7, 1e-6);
      EXPECT_GE(c.points, 900);
      EXPECT_EQ(c.misses, 0) << sim::to_string(ex) << ", first " << c.first_miss;
      EXPECT_LT(c.worst, 1e-9) << sim::to_string(ex);
    }
}

TEST(EnclosedLaw, ABoxContainsTheSimulatorsLawAtItsPoints) {
  for (const auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    const sim::Scenario s = sim::default_scenario(ex);
    const cl::Params P = cl::make_params(s);
    const sim::VirtualLaw law = sim::make_law(s);
    std::mt19937_64 gen(11);
    constexpr double r = 1e-4;  // the box's width in x1, x2 and u
    int n = 0;
    for (int k = 0; k < 2000 && n < 200; ++k) {
      Sample q;
      if (!draw(gen, law, 0.05, q)) continue;
      ++n;
      const cl::Law<I> L = cl::law_at<I>(P, I(q.t), I(q.x1, q.x1 + r), I(q.x2, q.x2 + r), I(q.u, q.u + r), I(q.dhat));
      for (int j = 0; j <= 4; ++j) {
        const double a = j / 4.0, b = 1.0 - a;
        const auto E = law.eval(q.t, q.x1 + a * r, q.x2 + b * r, q.dhat);
        ASSERT_TRUE(in(E.ubar, L.ubar) && in(E.e2, L.e2)) << sim::to_string(ex) << " at t = " << q.t;
      }
    }
    EXPECT_EQ(n, 200);
  }
}

TEST(EnclosedLaw, TwinAGainMovedBy1e6RelativeMissesTheSimulatorsUbar) {
  const sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  sim::Scenario moved = s;
  moved.control.k21 = s.control.k21 * (1.0 + 1e-6);
  const PointCheck c = check_points(cl::make_params(moved), s, 200, 13, 0.05);
  EXPECT_EQ(c.points, 200);
  EXPECT_GT(c.misses, 190);
}
