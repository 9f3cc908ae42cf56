// The baselines' loop (src/sim/simulate_baseline.hpp): every design on both examples under both
// monitors, its refusals, its summary.
#include "src/sim/simulate_baseline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "src/control/trigger.hpp"
#include "src/core/error.hpp"
#include "src/sim/simulate.hpp"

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
  // rbfnn and fts are time-triggered under every monitor: an event trigger names trigger.mode.
  for (const Design d : {Design::rbfnn, Design::fts})
    for (const Monitor m : {Monitor::continuous, Monitor::sampled, Monitor::fixed_step})
      for (const TriggerMode tm : {TriggerMode::aetm, TriggerMode::fixed}) {
        Scenario e = baseline(d, Example::numerical, m);
        e.trigger.mode = tm;
        EXPECT_EQ(invalid_field(e), "trigger.mode") << static_cast<int>(d) << " " << static_cast<int>(m);
      }
  // rbfnn's weights are more states than the dopri5 plant solver takes (fixed-step has none).
  for (const Monitor m : {Monitor::continuous, Monitor::sampled, Monitor::fixed_step}) {
    Scenario r = baseline(Design::rbfnn, Example::numerical, m);
    r.sim.solver = Solver::dopri5;
    EXPECT_EQ(invalid_field(r), m == Monitor::fixed_step ? "" : "sim.solver") << static_cast<int>(m);
    r.sim.solver = Solver::cvode;
    EXPECT_EQ(invalid_field(r), "");
  }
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

namespace {
Scenario short_run(Design d, Monitor m, double Ts, double t_end) {
  Scenario s = baseline(d, Example::numerical, m);
  s.sim.Ts = Ts;
  s.sim.output_dt = Ts;
  s.sim.t_end = t_end;
  if (d == Design::rbfnn) s.baseline.nn_tau = std::max(s.baseline.nn_tau, Ts);
  return s;
}
}  // namespace

TEST(SimulateBaseline, FtesoUnderContinuousMonitoringAgreesWithSampledMonitoringAtAFineTs) {
  // The proposed trigger with the FTESO; events are roots of the event condition located on
  // the solver's interpolant. Against the sampled loop at Ts = 1e-4 (the condition checked every
  // Ts): the same tracking (e1 on the grid, band time, effort, observer settling), and at least
  // as many events (continuous monitoring catches every crossing; the sampled count grows
  // towards it as Ts shrinks). The proposed design's own continuous run (src/sim/simulate.cpp)
  // triggers as often: the same laws, trigger and event machinery, another observer.
  Scenario p = default_scenario(Example::numerical);
  p.sim.monitor = Monitor::continuous;
  p.sim.t_end = 1.0;
  p.sim.Ts = p.sim.output_dt = 1e-3;
  const RunResult proposed = simulate(p);
  ASSERT_EQ(proposed.summary.status, RunStatus::ok);
  const BaselineResult fine = simulate_baseline(short_run(Design::fteso, Monitor::sampled, 1e-4, 1.0));
  const BaselineResult coarse = simulate_baseline(short_run(Design::fteso, Monitor::sampled, 1e-3, 1.0));
  ASSERT_EQ(fine.run.summary.status, RunStatus::ok) << fine.run.summary.message;
  // Every plant solver sim.solver and sim.lmm name: lmm = auto is Adams (no FTDO in y).
  for (const auto& [sv, lmm, name] :
       {std::tuple{Solver::dopri5, Lmm::automatic, "dopri5"}, std::tuple{Solver::cvode, Lmm::automatic, "cvode-adams"},
        std::tuple{Solver::cvode, Lmm::bdf, "cvode-bdf"}}) {
    SCOPED_TRACE(name);
    Scenario c = short_run(Design::fteso, Monitor::continuous, 1e-3, 1.0);
    c.sim.solver = sv;
    c.sim.lmm = lmm;
    const BaselineResult rc = simulate_baseline(c);
    const Summary& C = rc.run.summary;
    ASSERT_EQ(C.status, RunStatus::ok) << C.message;
    EXPECT_EQ(C.plant_solver, name);

    const Trajectory& T = rc.run.trajectory;
    ASSERT_EQ(T.t.size(), 1001U);
    // Events are roots, not grid instants: most event times are not multiples of Ts.
    long off_grid = 0;
    for (const Event& e : rc.run.events) off_grid += std::fabs(e.t / 1e-3 - std::round(e.t / 1e-3)) > 1e-6;
    EXPECT_GT(off_grid, static_cast<long>(rc.run.events.size()) / 2);
    ASSERT_TRUE(C.min_inter_event_s.has_value());
    EXPECT_GT(*C.min_inter_event_s, 0.0);
    // The tracking of the sampled loop at the fine Ts.
    const Trajectory& S = fine.run.trajectory;
    double err = 0.0;
    for (std::size_t k = 0; k < T.t.size(); ++k) {
      ASSERT_NEAR(S.t[10 * k], T.t[k], 1e-12);
      err = std::max(err, std::fabs(S.e1[10 * k] - T.e1[k]));
    }
    EXPECT_LT(err, 2e-3);
    ASSERT_TRUE(C.band_1pct_s && fine.run.summary.band_1pct_s);
    EXPECT_NEAR(*C.band_1pct_s, *fine.run.summary.band_1pct_s, 0.02);
    EXPECT_NEAR(C.max_abs_u, fine.run.summary.max_abs_u, 0.01 * fine.run.summary.max_abs_u);
    ASSERT_TRUE(C.observer_settling_s && fine.run.summary.observer_settling_s);
    EXPECT_NEAR(*C.observer_settling_s, *fine.run.summary.observer_settling_s, 0.02);
    EXPECT_GE(C.events, fine.run.summary.events);
    EXPECT_GE(fine.run.summary.events, coarse.run.summary.events);
    // Against the proposed run on its default solver (CVODE Adams). Event counts move with
    // the solver (docs/performance.md, "Event counts are not converged in the solver
    // settings"; the proposed run's own count under BDF is above its count under Adams), so
    // the count under BDF is not held to 10 % of Adams's.
    if (lmm != Lmm::bdf) {
      EXPECT_LT(std::labs(C.events - proposed.summary.events), proposed.summary.events / 10);
    }
  }
}

TEST(SimulateBaseline, SampledMonitoringIntegratesOnThePlantSolverSimSolverNames) {
  // Sampled monitoring runs on the proposed loop's plant solvers (plant_solver_kind), so a
  // comparison integrates every method alike. Time-triggered fts: every solver gives the same
  // run to the integrators' tolerance over the transient (the updates are at k Ts whatever the
  // solver); fteso's events are sampling instants.
  std::vector<double> ref;
  for (const auto& [sv, lmm, name] :
       {std::tuple{Solver::cvode, Lmm::automatic, "cvode-adams"}, std::tuple{Solver::cvode, Lmm::bdf, "cvode-bdf"},
        std::tuple{Solver::erk, Lmm::automatic, "erk"}, std::tuple{Solver::dopri5, Lmm::automatic, "dopri5"}}) {
    SCOPED_TRACE(name);
    // design d, sampled at Ts = 0.01 for 1 s on this plant solver; ok and named.
    auto run_on = [&, sv = sv, lmm = lmm, name = name](Design d) {
      Scenario s = short_run(d, Monitor::sampled, 1e-2, 1.0);
      s.sim.solver = sv;
      s.sim.lmm = lmm;
      BaselineResult r = simulate_baseline(s);
      EXPECT_EQ(r.run.summary.status, RunStatus::ok) << r.run.summary.message;
      EXPECT_EQ(r.run.summary.plant_solver, name);
      return r;
    };
    const BaselineResult r = run_on(Design::fts);
    EXPECT_EQ(r.run.summary.events, 100);
    const Trajectory& T = r.run.trajectory;
    ASSERT_EQ(T.t.size(), 101U);
    if (ref.empty()) ref = T.e1;
    double err = 0.0;
    for (std::size_t k = 0; k < T.t.size(); ++k)
      if (T.t[k] <= 0.5) err = std::max(err, std::fabs(T.e1[k] - ref[k]));
    EXPECT_LT(err, 1e-6);
    const BaselineResult rf = run_on(Design::fteso);
    EXPECT_GT(rf.run.summary.events, 5);
    EXPECT_LT(rf.run.summary.events, 100);
    for (const Event& e : rf.run.events) EXPECT_NEAR(e.t / 1e-2, std::round(e.t / 1e-2), 1e-9) << e.t;
  }
}

TEST(SimulateBaseline, EveryDesignRunsUnderContinuousMonitoringInsideTheBarriers) {
  for (const Design d : {Design::rbfnn, Design::fts, Design::fteso}) {
    Scenario s = baseline(d, Example::numerical, Monitor::continuous);
    s.sim.t_end = 5.0;
    const BaselineResult r = simulate_baseline(s);
    const Summary& S = r.run.summary;
    SCOPED_TRACE(static_cast<int>(d));
    ASSERT_EQ(S.status, RunStatus::ok) << S.message;
    EXPECT_TRUE(S.constraints_ok);
    EXPECT_GT(S.margin_e1, 0.0);
    EXPECT_EQ(r.run.trajectory.t.size(), 501U);
    EXPECT_EQ(r.run.trajectory.u.size(), 501U);
    EXPECT_TRUE(S.band_5pct_s.has_value());
    if (d != Design::fteso) {
      EXPECT_EQ(S.events, 500);  // time-triggered: an update at every k Ts but the last
    } else {
      EXPECT_LT(S.events, 500);
      EXPECT_GT(S.events, 10);
      EXPECT_TRUE(S.observer_settling_s.has_value());
    }
    // Time-triggered: the sampled loop's result, to the integrators' tolerance over the
    // transient (in the chattering that follows, sig^v amplifies rounding-level differences).
    if (d == Design::fts) {
      Scenario q = s;
      q.sim.monitor = Monitor::sampled;
      const BaselineResult rq = simulate_baseline(q);
      const Trajectory &A = r.run.trajectory, &B = rq.run.trajectory;
      double err = 0.0, ia = 0.0, ib = 0.0;
      for (std::size_t k = 0; k < A.t.size(); ++k) {
        if (A.t[k] <= 0.5) err = std::max(err, std::fabs(A.e1[k] - B.e1[k]));
        ia += std::fabs(A.e1[k]), ib += std::fabs(B.e1[k]);
      }
      EXPECT_LT(err, 1e-6);
      EXPECT_NEAR(ia, ib, 1e-3 * ib);
    }
  }
}

TEST(SimulateBaseline, ContinuousMonitoringStopsAtTheBarrierRootBetweenGridPoints) {
  // Weak gains and a coarse grid: e2 reaches its barrier between grid points. Continuous
  // monitoring locates the crossing as a root of the margin (no later than the sampled loop,
  // which sees it at the end of an accepted step); neither waits for the next grid point.
  Scenario s = baseline(Design::fts, Example::numerical, Monitor::continuous);
  s.control.k11 = s.control.k21 = 0.5;
  s.sim.Ts = s.sim.output_dt = 0.2;
  const Summary C = simulate_baseline(s).run.summary;
  s.sim.monitor = Monitor::sampled;
  const Summary S = simulate_baseline(s).run.summary;
  for (const Summary* x : {&C, &S}) {
    EXPECT_EQ(x->status, RunStatus::non_finite);
    EXPECT_FALSE(x->constraints_ok);
    EXPECT_NE(x->message.find("e2 reached the barrier"), std::string::npos) << x->message;
    EXPECT_GT(x->fail_t, 0.2);
    EXPECT_LT(x->fail_t, 0.4);
  }
  EXPECT_NE(C.message.find("between grid points"), std::string::npos) << C.message;
  EXPECT_LE(C.fail_t, S.fail_t);
}

TEST(SimulateBaseline, SampledMonitoringRecordsTheTrajectoryOnTheOutputGridAsTheProposedLoop) {
  // sim.output_dt = 0.05 over sampling instants Ts = 0.01: the trajectory has the 21 rows of the
  // output grid (the sampling instants between them are checked, not recorded), every column
  // as long as t, and the grid is the proposed loop's for the same settings.
  for (const Design d : {Design::fts, Design::fteso, Design::rbfnn}) {
    SCOPED_TRACE(static_cast<int>(d));
    Scenario s = short_run(d, Monitor::sampled, 1e-2, 1.0);
    s.sim.output_dt = 0.05;
    const BaselineResult r = simulate_baseline(s);
    ASSERT_EQ(r.run.summary.status, RunStatus::ok) << r.run.summary.message;
    const Trajectory& T = r.run.trajectory;
    ASSERT_EQ(T.t.size(), 21U);
    for (std::size_t j = 0; j < T.t.size(); ++j) EXPECT_EQ(T.t[j], static_cast<double>(j) * 0.05) << j;
    for (const auto* col : {&T.x1, &T.x2, &T.e1, &T.e2, &T.u, &T.varpi, &T.d, &T.dhat}) EXPECT_EQ(col->size(), 21U);
    Scenario p = s;
    p.control.design = Design::fixed_time;
    p.trigger.mode = TriggerMode::aetm;
    EXPECT_EQ(simulate(p).trajectory.t, T.t);
  }
}
