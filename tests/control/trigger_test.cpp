#include "src/control/trigger.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "src/control/observer.hpp"

using namespace ftaudit::sim;

TEST(Trigger, HoldsInsideTheThresholdAndFiresOnIt) {
  TriggerParams p;
  p.mode = TriggerMode::fixed;
  const Trigger tr{p, 1};
  const Thresholds th = tr.thresholds(0.3, 1.0);
  EXPECT_EQ(th.rho, 0.2);
  EXPECT_EQ(th.h, 0.4);
  // |varpi - u| < rho|u| + h: hold (negative); = : fire (zero); > : fire (positive).
  EXPECT_LT(Trigger::condition(10.0 + 2.3, 10.0, th), 0.0);
  EXPECT_NEAR(Trigger::condition(10.0 + 2.4, 10.0, th), 0.0, 1e-12);
  EXPECT_GT(Trigger::condition(10.0 - 2.5, 10.0, th), 0.0);
}

TEST(Trigger, AdaptiveThresholdsFollowEqs48And49) {
  TriggerParams p;  // aetm: lambda1 0.2, lambda2 0.1, lambda3 0.4, lambda4 0.2, eps 0.8, Phi 0.01
  const Trigger tr{p, 1};
  auto th = tr.thresholds(0.5, +1.0);  // far, growing: tighten by eps
  EXPECT_DOUBLE_EQ(th.rho, 0.2 * 0.8);
  EXPECT_DOUBLE_EQ(th.h, 0.4 * 0.8);
  th = tr.thresholds(-0.5, -1.0);  // far, shrinking: relax by 1/eps
  EXPECT_DOUBLE_EQ(th.rho, 0.2 / 0.8);
  EXPECT_DOUBLE_EQ(th.h, 0.4 / 0.8);
  th = tr.thresholds(0.005, 0.0);  // near (|e2| <= Phi), steady
  EXPECT_DOUBLE_EQ(th.rho, 0.1);
  EXPECT_DOUBLE_EQ(th.h, 0.2);
}

// Eqs. 50-54: whenever |varpi - u| <= rho|u| + h, e2 u <= e2 u_bar + 0.2785 kappa + h^2/2 (r = 1, 2).
TEST(Trigger, HeldControlSatisfiesEq54WheneverTheTriggerHolds) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int r : {1, 2}) {
    TriggerParams p;
    p.mode = TriggerMode::fixed;
    const Trigger tr{p, r};
    for (int i = 0; i < 20000; ++i) {
      const double e2 = 3.0 * U(rng), ubar = 50.0 * U(rng);
      const double varpi = tr.varpi(e2, ubar, p.rho);
      // any u with |varpi - u| <= rho|u| + h: varpi = (1 + xi2 rho) u + xi1 h
      const double xi1 = U(rng), xi2 = U(rng);
      const double u = (varpi - xi1 * p.h) / (1.0 + xi2 * p.rho);
      ASSERT_LE(Trigger::condition(varpi, u, {p.rho, p.h}), 1e-12);
      const double z = ipow(e2, 2 * r - 1);
      EXPECT_LE(z * u, z * ubar + 0.2785 * p.kappa + 0.5 * p.h * p.h + 1e-9 * (1 + std::fabs(z * ubar)));
    }
  }
}

TEST(Trigger, FlippedVarpiSignViolatesEq54) {
  TriggerParams p;
  p.mode = TriggerMode::fixed;
  const Trigger tr{p, 1};
  const double e2 = 1.0, ubar = 5.0;
  const double u = -tr.varpi(e2, ubar, p.rho);  // the mutated twin: u = +(1+rho)(...)
  EXPECT_GT(e2 * u, e2 * ubar + 0.2785 * p.kappa + 0.5 * p.h * p.h);
}

// The promise made to the root finder (PlantSolverSettings::switches): the adaptive rho, h
// are equal at any two (e2, e2') whose switching functions have the same signs, over a grid
// that straddles e2 = 0, e2' = 0 and |e2| = Phi. Mutated twin: without |e2| - Phi the promise
// is broken (two points with equal signs of e2 and e2' get different thresholds).
TEST(Trigger, AdaptiveThresholdsAreConstantWhileTheSwitchingFunctionsKeepTheirSigns) {
  TriggerParams p;
  p.mode = TriggerMode::aetm;
  const Trigger tr{p, 1};
  std::vector<double> e2s, e2dots;
  for (double m : {0.0, 0.3, 0.99, 1.0, 1.01, 2.0, 50.0})
    for (double sgn : {-1.0, 1.0}) e2s.push_back(sgn * m * p.Phi);
  for (double v : {-3.0, -1e-9, 0.0, 1e-9, 3.0}) e2dots.push_back(v);
  auto sign = [](double x) { return (x > 0.0) - (x < 0.0); };
  auto th = [&](double e2, double e2dot) {
    const double delta = e2 > 0.0 ? e2dot : (e2 < 0.0 ? -e2dot : 0.0);  // as the loop computes it
    return tr.thresholds(e2, delta);
  };
  int compared = 0;
  bool twin_broken = false;
  for (double a2 : e2s)
    for (double ad : e2dots)
      for (double b2 : e2s)
        for (double bd : e2dots) {
          const auto wa = tr.switches(a2, ad), wb = tr.switches(b2, bd);
          bool same = true;
          for (std::size_t k = 0; k < Trigger::kSwitches; ++k) same = same && sign(wa[k]) == sign(wb[k]);
          const Thresholds ta = th(a2, ad), tb = th(b2, bd);
          const bool equal = ta.rho == tb.rho && ta.h == tb.h;
          if (same) {
            ++compared;
            EXPECT_TRUE(equal) << "e2 = " << a2 << ", e2' = " << ad << " vs e2 = " << b2 << ", e2' = " << bd;
          }
          if (sign(wa[0]) == sign(wb[0]) && sign(wa[1]) == sign(wb[1]) && !equal) twin_broken = true;
        }
  EXPECT_GT(compared, 100);
  EXPECT_TRUE(twin_broken) << "dropping |e2| - Phi from the switches should break the promise";
}

TEST(Observer, LiteralFormDrivesTheErrorTowardsZeroFromBothSides) {
  ObserverParams p;
  const Observer o{p};
  EXPECT_GT(o.dhat_dot_literal(0.3), 0.0);
  EXPECT_LT(o.dhat_dot_literal(-0.3), 0.0);
  EXPECT_DOUBLE_EQ(o.dhat_dot_literal(0.25), 15.0 * (2.0 * 0.5 + 2.0 * std::pow(0.25, 1.5)));
}

// decide() is the one trigger decision of both loops (n = 2 and order n): the thresholds at
// Delta = sign(e) e', varpi and the condition, exactly as composed from the parts.
TEST(Trigger, DecideComposesThresholdsVarpiAndTheConditionAtTheErrorsGrowth) {
  const Trigger tr{TriggerParams{}, 1};  // aetm
  for (const double e : {-0.5, -0.004, 0.0, 0.004, 0.5})
    for (const double e_dot : {-2.0, 0.0, 3.0}) {
      const double ubar = 1.7, u = -0.4;
      const double delta = e > 0.0 ? e_dot : (e < 0.0 ? -e_dot : 0.0);
      const Thresholds th = tr.thresholds(e, delta);
      const double vp = tr.varpi(e, ubar, th.rho);
      const Trigger::Decision D = tr.decide(e, e_dot, ubar, u);
      EXPECT_EQ(D.th.rho, th.rho);
      EXPECT_EQ(D.th.h, th.h);
      EXPECT_EQ(D.varpi, vp);
      EXPECT_EQ(D.cond, Trigger::condition(vp, u, th));
    }
  // A shrinking error relaxes the thresholds, a growing one tightens them.
  EXPECT_GT(tr.decide(0.5, -1.0, 1.0, 0.0).th.rho, tr.decide(0.5, 1.0, 1.0, 0.0).th.rho);
  EXPECT_GT(tr.decide(-0.5, 1.0, 1.0, 0.0).th.rho, tr.decide(-0.5, -1.0, 1.0, 0.0).th.rho);
}
