// The observer-alone independence check (Theorem 1) and its finite-time twin.
#include "montecarlo/observer_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace mc = ftaudit::montecarlo;

TEST(ObserverAlone, FixedTimeObserverSettlesFromEveryInitialErrorUpTo1e9AndSaturates) {
  const auto s = ftaudit::sim::default_scenario(ftaudit::sim::Example::numerical);
  mc::ObserverSweepConfig c;
  c.per_decade = 1;
  c.horizon_s = 5.0;
  const auto j = mc::observer_sweep(s, c);
  const auto& ft = j["fixed_time"];
  EXPECT_EQ(ft["unsettled"], 0);
  EXPECT_EQ(ft["verdict"], "saturates_no_bound_given") << ft.dump(2);
  EXPECT_LT(ft["trend"]["tail"]["slope"].get<double>(), 0.05);
  // With a bound below the measured supremum the check must fail.
  c.t1_bound_s = 0.5 * ft["supremum_settling_s"].get<double>();
  EXPECT_EQ(mc::observer_sweep(s, c)["fixed_time"]["verdict"], "bound_exceeded");
}

TEST(ObserverAlone, FiniteTimeBaselineFailsTheIndependenceCheck) {
  const auto s = ftaudit::sim::default_scenario(ftaudit::sim::Example::numerical);
  mc::ObserverSweepConfig c;
  c.per_decade = 1;
  c.horizon_s = 5.0;
  const auto j = mc::observer_sweep(s, c);
  const auto& bl = j["finite_time"];
  EXPECT_EQ(bl["verdict"], "not_independent") << bl.dump(2);
  // T_s ~ |d~(0)|^(1 - iota): elasticity near 1 - iota = 0.5 on the settled tail.
  EXPECT_GT(bl["trend"]["tail"]["slope"].get<double>(), 0.3);
}

TEST(ObserverAlone, SettlingTimeFromALargeErrorMatchesTheClosedFormOfTheVarsigmaTerm) {
  // Without disturbance (a1 = a2 = 0) and c1 = tiny, d~' = -kd c2 |d~|^varsigma sign(d~):
  // time from D to the band b is (b^(1-vs) - D^(1-vs)) / (kd c2 (vs - 1)).
  auto s = ftaudit::sim::default_scenario(ftaudit::sim::Example::numerical);
  s.disturbance.a1 = 0.1;
  s.disturbance.a2 = 0.0;
  s.disturbance.w1 = 0.0;  // d = 0 * ..., d' = 0; band from a1 only
  s.observer.c1 = 1e-12;
  const double band = s.sim.observer_band * 0.1;
  const double D = 1e6, vs = s.observer.varsigma, k = s.observer.kd * s.observer.c2;
  const double expect = (std::pow(band, 1 - vs) - std::pow(D, 1 - vs)) / (k * (vs - 1));
  const auto r = mc::observer_error_run(s, D, true, 10.0);
  ASSERT_EQ(r.status, "ok");
  EXPECT_NEAR(r.settle_s, expect, 1e-5 * expect);
}
