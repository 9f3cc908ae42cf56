// The baselines' own promises (src/sim/baseline_checks.hpp) and their mutated twins.
#include "src/sim/baseline_checks.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "src/sim/simulate_baseline.hpp"

using namespace ftaudit::sim;

namespace {

Scenario baseline_scenario(Design d, Example ex = Example::numerical) {
  Scenario s = default_scenario(ex);
  s.control.design = d;
  s.sim.monitor = Monitor::sampled;
  s.trigger.mode = TriggerMode::ttm;
  return s;
}

void print(const char* name, const PromiseVerdict& v) {
  std::cout << name << ": " << (v.holds ? "holds" : "fails") << " -- " << v.why << "\n";
  for (const auto& [k, x] : v.figures) std::cout << "  " << k << " = " << x << "\n";
}

}  // namespace

TEST(BaselineChecks, RbfnnWeightsBoundedAndErrorInItsResidualSet) {
  for (const Example ex : {Example::numerical, Example::robot_arm})
    for (const Monitor m : {Monitor::sampled, Monitor::fixed_step}) {
      Scenario s = baseline_scenario(Design::rbfnn, ex);
      s.sim.monitor = m;
      const PromiseVerdict v = check_rbfnn_promise(s);
      print("rbfnn", v);
      EXPECT_TRUE(v.holds) << v.why;
    }
}

TEST(BaselineChecks, RbfnnTwinWithAFlippedAdaptiveLawFails) {
  // Fixed-step: the twin drives e1 to its barrier, where an adaptive step size would shrink
  // without end (the sampled run stops there only when sim.max_steps is spent).
  for (const Example ex : {Example::numerical, Example::robot_arm}) {
    Scenario s = baseline_scenario(Design::rbfnn, ex);
    s.sim.monitor = Monitor::fixed_step;
    BaselineController twin = make_baseline_controller(s);
    twin.nn.adapt_sign = -1.0;
    const PromiseVerdict v = check_rbfnn_promise(s, &twin);
    print("rbfnn twin", v);
    EXPECT_FALSE(v.holds);
  }
}

TEST(BaselineChecks, FtsFiniteTimeBoundAndSettlingTimeGrowingWithTheInitialError) {
  for (const Example ex : {Example::numerical, Example::robot_arm}) {
    const PromiseVerdict v = check_fts_promise(baseline_scenario(Design::fts, ex));
    print("fts", v);
    EXPECT_TRUE(v.holds) << v.why;
  }
}

TEST(BaselineChecks, FtsTwinWithALinearExponentFails) {
  const Scenario s = baseline_scenario(Design::fts);
  ControlParams wrong = s.control;
  wrong.v = 1.0;  // exponential, not finite-time
  const PromiseVerdict v = check_fts_promise(s, {}, &wrong);
  print("fts twin", v);
  EXPECT_FALSE(v.holds);
}

TEST(BaselineChecks, FtesoErrorConvergesIndependentlyOfItsInitialValue) {
  for (const Example ex : {Example::numerical, Example::robot_arm}) {
    Scenario s = baseline_scenario(Design::fteso, ex);
    s.trigger.mode = TriggerMode::aetm;
    const PromiseVerdict v = check_fteso_promise(s);
    print("fteso", v);
    EXPECT_TRUE(v.holds) << v.why;
  }
}

TEST(BaselineChecks, FtesoTwinWithoutTheHighDegreeExponentsFails) {
  const Scenario s = baseline_scenario(Design::fteso);
  BaselineParams p = s.baseline;
  p.eso_gamma = 1.0;  // gamma_i = 1: linear far from 0, the settling time grows with the error
  const FixedTimeEso twin = FixedTimeEso::from(p);
  const PromiseVerdict v = check_fteso_promise(s, {}, &twin);
  print("fteso twin", v);
  EXPECT_FALSE(v.holds);
}
