// The baselines' loop (src/sim/simulate_baseline.hpp): every design on both examples under both
// monitors, its refusals, its summary.
#include "src/sim/simulate_baseline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "src/control/trigger.hpp"
#include "src/core/error.hpp"

using namespace ftaudit::sim;

namespace {
Scenario baseline(Design d, Example ex, Monitor m) {
  Scenario s = default_scenario(ex);
  s.control.design = d;
  s.sim.monitor = m;
  s.trigger.mode = d == Design::fteso ? TriggerMode::aetm : TriggerMode::ttm;
  return s;
}
std::string invalid_field(const Scenario& s) {
  try {
    validate(s);
  } catch (const ftaudit::InvalidParameter& e) {
    return e.field();
  }
  return "";
}
}  // namespace

TEST(SimulateBaseline, EveryDesignRunsBothExamplesUnderBothMonitorsInsideTheBarriers) {
  for (const Design d : {Design::rbfnn, Design::fts, Design::fteso})
    for (const Example ex : {Example::numerical, Example::robot_arm})
      for (const Monitor m : {Monitor::sampled, Monitor::fixed_step}) {
        const BaselineResult r = simulate_baseline(baseline(d, ex, m));
        const Summary& S = r.run.summary;
        SCOPED_TRACE(static_cast<int>(d) * 100 + static_cast<int>(ex) * 10 + static_cast<int>(m));
        EXPECT_EQ(S.status, RunStatus::ok) << S.message;
        EXPECT_TRUE(S.constraints_ok);
        EXPECT_GT(S.margin_e1, 0.0);
        EXPECT_GT(S.margin_e2, 0.0);
        EXPECT_TRUE(S.band_5pct_s.has_value());
        EXPECT_EQ(r.run.trajectory.t.size(), 2001U);
        EXPECT_EQ(r.run.trajectory.u.size(), 2001U);
        // rbfnn and fts are time-triggered: an update at every sample but the last.
        if (d != Design::fteso) {
          EXPECT_EQ(S.events, 2000);
        } else {
          EXPECT_LT(S.events, 2000);
        }
        // Only fteso estimates d. Under fixed-step RK4 at Ts = 0.01 its estimate (like the
        // FTDO's) need not enter the 0.5 % band on the arm: the low powers chatter at that step.
        if (d != Design::fteso) {
          EXPECT_FALSE(S.observer_settling_s.has_value());
        } else if (m == Monitor::sampled) {
          EXPECT_TRUE(S.observer_settling_s.has_value());
        }
      }
}

TEST(SimulateBaseline, RefusesWhatItCannotRunNamingTheKey) {
  EXPECT_EQ(invalid_field(baseline(Design::rbfnn, Example::numerical, Monitor::continuous)), "sim.monitor");
  Scenario s = baseline(Design::fts, Example::numerical, Monitor::sampled);
  s.trigger.mode = TriggerMode::aetm;
  EXPECT_EQ(invalid_field(s), "trigger.mode");
  s = baseline(Design::rbfnn, Example::chain, Monitor::sampled);
  EXPECT_EQ(invalid_field(s), "control.design");
  s = baseline(Design::rbfnn, Example::numerical, Monitor::sampled);
  s.baseline.nn_nodes = 1;
  EXPECT_EQ(invalid_field(s), "rbfnn.nodes");
  s.baseline.nn_nodes = 7;
  s.baseline.nn_tau = 0.001;  // below Ts / 2
  EXPECT_EQ(invalid_field(s), "rbfnn.tau");
  s = baseline(Design::fteso, Example::numerical, Monitor::sampled);
  s.baseline.eso_alpha = 0.6;  // alpha_3 = 3 alpha - 2 <= 0
  EXPECT_EQ(invalid_field(s), "fteso.alpha");
  s.baseline.eso_alpha = 0.8;
  s.baseline.eso_gamma = 1.5;
  EXPECT_EQ(invalid_field(s), "fteso.gamma");
  // The proposed loop and the baselines' loop each refuse the other's designs.
  EXPECT_THROW(simulate(baseline(Design::fts, Example::numerical, Monitor::sampled)), ftaudit::InvalidParameter);
  Scenario p = default_scenario(Example::numerical);
  p.sim.monitor = Monitor::sampled;
  EXPECT_THROW(simulate_baseline(p), ftaudit::InvalidParameter);
}

TEST(SimulateBaseline, FtsIsTheFiniteTimeLawWithoutObserver) {
  // fts applies u_bar of the finite-time VirtualLaw with d_hat = 0 at every sample.
  const Scenario s = baseline(Design::fts, Example::numerical, Monitor::fixed_step);
  const BaselineResult r = simulate_baseline(s);
  ControlParams c = s.control;
  c.design = Design::finite_time;
  const VirtualLaw L = VirtualLaw::from(Plant::model(s.example, s.plant, s.disturbance), s.reference, s.barrier, c);
  const Trajectory& T = r.run.trajectory;
  for (std::size_t k = 0; k + 1 < T.t.size(); k += 97) {
    const double ubar = L.eval(T.t[k], T.x1[k], T.x2[k], 0.0).ubar;
    EXPECT_DOUBLE_EQ(T.u[k], ubar) << T.t[k];
    EXPECT_EQ(T.dhat[k], 0.0);
  }
}

TEST(SimulateBaseline, FtesoUsesTheProposedLawsAndTriggerWithItsObserversEstimate) {
  // Under ttm the applied u is varpi of eq. 47 at d_hat = z_2, i.e. the proposed law's.
  Scenario s = baseline(Design::fteso, Example::numerical, Monitor::fixed_step);
  s.trigger.mode = TriggerMode::ttm;
  const BaselineResult r = simulate_baseline(s);
  const VirtualLaw L =
      VirtualLaw::from(Plant::model(s.example, s.plant, s.disturbance), s.reference, s.barrier, s.control);
  const Trigger trig{s.trigger, s.control.r};
  const Trajectory& T = r.run.trajectory;
  for (std::size_t k = 1; k + 1 < T.t.size(); k += 89) {
    const VirtualLaw::Eval E = L.eval(T.t[k], T.x1[k], T.x2[k], T.dhat[k]);
    EXPECT_NEAR(T.u[k], trig.varpi(E.e2, E.ubar, s.trigger.rho), 1e-9 * (1.0 + std::fabs(T.u[k]))) << T.t[k];
  }
}
