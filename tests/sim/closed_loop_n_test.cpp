// ClosedLoopN (src/sim/closed_loop_n.hpp): the right-hand side is the true plant of order n under
// the held u (and the implementable FTDO's z, d_hat), with the twin that holds another u; the root
// functions are the barrier margins of e_1..e_n, then eq. 47's condition, then the switches.
#include "src/sim/closed_loop_n.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/scenario/components.hpp"

using namespace ftaudit::sim;

namespace {

struct Parts {
  Scenario s;
  OrderNPlant truth;
  BacksteppingN law;
  Trigger trig;
  Observer obs;
  explicit Parts(int n, ObserverForm f = ObserverForm::literal)
      : s([n, f] {
          Scenario x = default_scenario(Example::chain);
          x.plant.n = n;
          x.observer.form = f;
          return x;
        }()),
        truth(true_plant_n(s)),
        law(make_laws_n(s)),
        trig{s.trigger, s.control.r},
        obs{s.observer} {}
  LoopModelN model() const { return {truth, law, trig, obs, s.observer.form == ObserverForm::implementable}; }
};

/// The largest difference between ClosedLoopN's rhs under held u_sys and the plant's x' under u.
double rhs_gap(const Parts& p, double u_sys, double u) {
  ClosedLoopN sys(p.model(), false, false);
  sys.hold(u_sys);
  const double t = 0.3;
  ClosedLoopN::Y y{0.2, -0.4, 0.7, 0.1, -0.3, 0.5, 0.0, 0.0};
  if (p.s.observer.form == ObserverForm::implementable) {
    y[static_cast<std::size_t>(p.truth.n)] = 0.05;
    y[static_cast<std::size_t>(p.truth.n + 1)] = y[static_cast<std::size_t>(p.truth.n - 1)] - 0.01;
  }
  ClosedLoopN::Y yd{};
  sys.rhs(t, y.data(), yd.data());
  const int n = p.truth.n;
  double gap = 0.0;
  for (int i = 1; i < n; ++i)
    gap = std::max(gap, std::fabs(yd[static_cast<std::size_t>(i - 1)] -
                                  (p.truth.f(i, y.data()) + p.truth.g(i, y.data()) * y[static_cast<std::size_t>(i)])));
  gap = std::max(gap, std::fabs(yd[static_cast<std::size_t>(n - 1)] -
                                (p.truth.f(n, y.data()) + p.truth.g(n, y.data()) * u + p.truth.d(t))));
  if (p.s.observer.form == ObserverForm::implementable) {
    double zdot = 0.0, dhatdot = 0.0;
    const double sigma = y[static_cast<std::size_t>(n - 1)] - y[static_cast<std::size_t>(n + 1)];
    p.obs.implementable(sigma, p.law.model().f(n, y.data()) + p.law.model().g(n, y.data()) * u,
                        y[static_cast<std::size_t>(n)], zdot, dhatdot);
    gap = std::max(gap, std::fabs(yd[static_cast<std::size_t>(n)] - dhatdot));
    gap = std::max(gap, std::fabs(yd[static_cast<std::size_t>(n + 1)] - zdot));
  }
  return gap;
}

}  // namespace

TEST(ClosedLoopN, TheRightHandSideIsThePlantOfOrderNUnderTheHeldInput) {
  for (int n = 2; n <= 6; ++n)
    for (const ObserverForm f : {ObserverForm::literal, ObserverForm::implementable})
      EXPECT_EQ(rhs_gap(Parts(n, f), 1.5, 1.5), 0.0) << "n = " << n;
}

TEST(ClosedLoopN, TheTwinHoldingAnotherInputFailsTheRightHandSideCheck) {
  EXPECT_GT(rhs_gap(Parts(3), 1.5, 1.6), 1e-3);
}

namespace {
/// Whether sys's root functions at x(0) are the margins of e_1..e_3, the condition and the three
/// switches, in that order (sys: the implementable chain of order 3 under u = -2).
bool roots_in_order(const Parts& p, ClosedLoopN& sys) {
  sys.hold(-2.0);
  // x(0) of the scenario (every e_i inside its barrier), d_hat = 0.05, z = x3 - 0.01
  const auto x0 = initial_state_n(p.s);
  const ClosedLoopN::Y y{x0[0], x0[1], x0[2], 0.05, x0[2] - 0.01, 0.0, 0.0, 0.0};
  double g[8] = {};
  if (!sys.roots(0.0, y.data(), g)) return false;
  const ClosedLoopN::Seen s = sys.see(0.0, y.data(), y[3]);
  if (!std::isfinite(s.D.cond)) return false;
  bool ok = true;
  for (int i = 1; i <= 3; ++i) ok = ok && g[i - 1] == p.law.step(i).b.margin(s.E.e[static_cast<std::size_t>(i - 1)]);
  ok = ok && g[3] == s.D.cond;
  const auto w = p.trig.switches(s.E.e[2], s.en_dot);
  for (std::size_t k = 0; k < w.size(); ++k) ok = ok && g[4 + k] == w[k];
  return ok;
}
}  // namespace

TEST(ClosedLoopN, RootFunctionsAreTheMarginsThenTheConditionThenTheSwitches) {
  const Parts p(3, ObserverForm::implementable);
  ClosedLoopN sys(p.model(), true, true);
  ASSERT_EQ(sys.ny(), 5);
  ASSERT_EQ(sys.nroots(), 4);
  ASSERT_EQ(sys.nswitches(), Trigger::kSwitches);
  EXPECT_TRUE(roots_in_order(p, sys));
}

TEST(ClosedLoopN, TheTwinWithoutSwitchesFailsTheRootOrderCheck) {
  const Parts p(3, ObserverForm::implementable);
  ClosedLoopN sys(p.model(), true, false);
  EXPECT_EQ(sys.nswitches(), 0u);
  EXPECT_FALSE(roots_in_order(p, sys));
}

// see() keeps the laws' evaluation at the last (t, x, d_hat): every one of them, to the last bit,
// is part of the key, and the kept evaluation is the one eval() gives.
TEST(ClosedLoopN, WhatTheTriggerSeesIsTheLawsAtEveryBitOfTimeStateAndEstimate) {
  Parts p(3);
  ClosedLoopN sys(p.model(), true, true);
  const double t = 0.25, dh = 0.1;
  double y[3] = {std::sin(t) + 0.1, 0.0, 0.0};  // e_i = 0.1 inside every barrier
  y[1] = p.law.alpha(1, t, y) + 0.1;
  y[2] = p.law.alpha(2, t, y) + 0.1;
  ASSERT_TRUE(std::isfinite(p.law.eval(t, y, dh).ubar));
  auto ubar = [&](double tt, const double* yy, double d) { return sys.see(tt, yy, d).E.ubar; };
  const double u0 = ubar(t, y, dh);
  EXPECT_EQ(u0, p.law.eval(t, y, dh).ubar);
  EXPECT_EQ(ubar(t, y, dh), u0);           // asked again: the same evaluation
  for (const double step : {0.0, 1e-3}) {  // the next double, and a move the laws show
    auto next = [step](double v) { return step == 0.0 ? std::nextafter(v, 1.0) : v + step; };
    EXPECT_EQ(ubar(t, y, next(dh)), p.law.eval(t, y, next(dh)).ubar);
    EXPECT_EQ(ubar(next(t), y, dh), p.law.eval(next(t), y, dh).ubar);
    for (int i = 0; i < 3; ++i) {
      double z[3] = {y[0], y[1], y[2]};
      z[i] = next(z[i]);
      EXPECT_EQ(ubar(t, z, dh), p.law.eval(t, z, dh).ubar) << "x" << i + 1;
      if (step > 0.0) {
        EXPECT_NE(ubar(t, z, dh), u0) << "x" << i + 1;
      }
    }
    if (step > 0.0) {
      EXPECT_NE(ubar(t, y, next(dh)), u0);
      EXPECT_NE(ubar(next(t), y, dh), u0);
    }
  }
}

// law_evals counts the evaluations see() makes, not those its kept evaluation answers; roots()
// evaluates through see().
TEST(ClosedLoopN, TheLawEvaluationsCountedAreThoseNotAnsweredByTheKeptOne) {
  const Parts p(3, ObserverForm::implementable);
  ClosedLoopN sys(p.model(), true, true);
  const double t = 0.25, dh = 0.1;
  double y[5] = {std::sin(t) + 0.1, 0.0, 0.0, dh, 0.0};  // x_1..x_3, d_hat, z
  y[1] = p.law.alpha(1, t, y) + 0.1;
  y[2] = p.law.alpha(2, t, y) + 0.1;
  y[4] = y[2];
  EXPECT_EQ(sys.law_evals(), 0);
  sys.see(t, y, dh);
  sys.see(t, y, dh);
  EXPECT_EQ(sys.law_evals(), 1);
  sys.see(t, y, std::nextafter(dh, 1.0));
  EXPECT_EQ(sys.law_evals(), 2);
  double g[12] = {};
  ASSERT_TRUE(sys.roots(t, y, g));
  ASSERT_TRUE(sys.roots(t, y, g));
  EXPECT_EQ(sys.root_evals(), 2);
  EXPECT_EQ(sys.law_evals(), 3);
}

// Under sampled monitoring the root functions are the barrier margins alone: roots() evaluates
// the errors (BacksteppingN::errors), which see()'s kept evaluation at (t, x) answers whatever
// its d_hat, and the margins equal those of see()'s errors.
TEST(ClosedLoopN, TheSampledRootsEvaluateTheErrorsAloneAndTheKeptEvaluationAnswersThem) {
  const Parts p(3, ObserverForm::implementable);
  ClosedLoopN sys(p.model(), false, false);
  ClosedLoopN twin(p.model(), true, false);  // continuous: roots() through see()
  const double t = 0.25, dh = 0.1;
  double y[5] = {std::sin(t) + 0.1, 0.0, 0.0, dh, 0.0};
  y[1] = p.law.alpha(1, t, y) + 0.1;
  y[2] = p.law.alpha(2, t, y) + 0.1;
  y[4] = y[2];
  double g[12] = {}, h[12] = {};
  ASSERT_EQ(sys.nroots(), 3);
  ASSERT_TRUE(sys.roots(t, y, g));
  ASSERT_TRUE(sys.roots(t, y, g));
  EXPECT_EQ(sys.law_evals(), 1);  // the second answered by the kept errors
  ASSERT_TRUE(twin.roots(t, y, h));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(g[i], h[i]) << "margin of e" << i + 1;
  const double t2 = std::nextafter(t, 1.0);
  sys.see(t2, y, 0.7);
  EXPECT_EQ(sys.law_evals(), 2);
  ASSERT_TRUE(sys.roots(t2, y, g));  // see()'s evaluation at (t2, y), d_hat = 0.7, answers
  EXPECT_EQ(sys.law_evals(), 2);
  y[0] = std::nextafter(y[0], 1.0);
  ASSERT_TRUE(sys.roots(t2, y, g));
  EXPECT_EQ(sys.law_evals(), 3);
  EXPECT_EQ(sys.root_evals(), 4);
}
