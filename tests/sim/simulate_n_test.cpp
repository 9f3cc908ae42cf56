// The closed loop of order n (src/sim/simulate_n.hpp) under continuous monitoring and with the
// implementable FTDO: every run ends at t_end or with a named status, time and finite state;
// events are located (the condition changes sign within kEventBracket_s before each), with the
// twin whose solver reports roots mid-step; the chain of order 2 against the n = 2 loop; Zeno
// bursts end at the guard; the implementable FTDO tracks d, with an under-gained twin; the
// evaluation counts of the summary (law_evals, rhs_evals, root_evals).
#include "src/sim/simulate_n.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "src/scenario/components.hpp"
#include "src/scenario/keys.hpp"
#include "src/sim/simulate.hpp"
#include "tests/sim/mutants.hpp"

using namespace ftaudit::sim;

namespace {

/// The chain of order n or the motor-arm from the gentle start (docs_tables.py gentle_start():
/// e2(0) = 0.1, Ts = 0.001), continuous monitoring, to t_end.
Scenario continuous(Example ex, int n, double t_end) {
  Scenario s = default_scenario(ex);
  if (ex == Example::chain) s.plant.n = n;
  s.sim.monitor = Monitor::continuous;
  s.sim.Ts = 0.001;
  s.sim.t_end = t_end;
  s.init.x2 = -4.31228524746027;
  return s;
}

bool named_end(const SummaryN& S, std::string& why) {
  if (S.status == RunStatus::ok) return true;
  if (S.message.empty()) {
    why = "a failed run without a message";
    return false;
  }
  if (!(S.fail_t >= 0.0 && S.fail_t <= 20.0)) {
    why = "fail_t outside the run";
    return false;
  }
  if (S.fail_state.size() != static_cast<std::size_t>(S.n) + 1) {
    why = "fail_state has the wrong length";
    return false;
  }
  for (double v : S.fail_state)
    if (!std::isfinite(v)) {
      why = "a non-finite entry in fail_state";
      return false;
    }
  return true;
}

/// Events with a bracket (the step began before t_k - kEventBracket_s) that have no sign
/// change of the condition in it; and how many were checked.
struct BracketCount {
  long checked = 0, unlocated = 0;
};
BracketCount unlocated_events(const RunResultN& r) {
  BracketCount c;
  for (const EventBracket& b : r.brackets) {
    if (std::isnan(b.before)) continue;
    ++c.checked;
    if (!(b.before < 0.0 && b.at >= 0.0)) ++c.unlocated;
  }
  return c;
}

}  // namespace

TEST(SimulateN, ContinuousRunsOfOrderTwoThreeAndFourAndTheMotorArmEndAtTheHorizonOrWithANamedStatus) {
  struct Case {
    Example ex;
    int n;
  };
  for (const Case c :
       {Case{Example::chain, 2}, Case{Example::chain, 3}, Case{Example::chain, 4}, Case{Example::motor_arm, 3}}) {
    const RunResultN r = simulate_n(continuous(c.ex, c.n, 3.0), true);
    std::string why;
    EXPECT_TRUE(named_end(r.summary, why)) << to_string(c.ex) << " n = " << c.n << ": " << why;
    EXPECT_GE(r.summary.events, 1);
    std::printf("%s n = %d: %s at %.4g s, %ld events (%s)\n", to_string(c.ex).c_str(), c.n,
                to_string(r.summary.status).c_str(),
                r.summary.status == RunStatus::ok ? r.summary.t_final : r.summary.fail_t, r.summary.events,
                r.summary.message.c_str());
  }
}

TEST(SimulateN, EveryLocatedEventHasTheConditionsSignChangeWithinItsBracket) {
  for (const int n : {2, 3}) {
    for (const Solver solver : {Solver::cvode, Solver::dopri5}) {
      Scenario s = continuous(Example::chain, n, 2.0);
      s.sim.solver = solver;
      const RunResultN r = simulate_n(s, true);
      const BracketCount c = unlocated_events(r);
      EXPECT_GT(c.checked, 10) << "n = " << n;
      EXPECT_EQ(c.unlocated, 0) << "n = " << n << ", solver " << static_cast<int>(solver) << ": of " << c.checked;
    }
  }
}

TEST(SimulateN, TheTwinWhoseSolverReportsRootsMidStepFailsTheBracketCheck) {
  const RunResultN r = simulate_n(continuous(Example::chain, 2, 2.0), true, mutants::mid_step_roots());
  const BracketCount c = unlocated_events(r);
  ASSERT_GT(c.checked, 0);
  EXPECT_GT(c.unlocated, c.checked / 2) << "the mid-step twin's events look located";
}

namespace {
/// The n = 2 loop's continuous run of the numerical example and the order-n loop's of the chain
/// of order 2 (the same f, g, laws, trigger, d), observer form f; chain_k11 moves the chain's
/// k11 (a mutated twin: a different system).
std::string order_two_disagreement(ObserverForm f, double chain_k11, long& ea, long& eb) {
  Scenario two = default_scenario(Example::numerical);
  two.sim.monitor = Monitor::continuous;
  two.observer.form = f;
  RunOptions o;
  o.record_trajectory = false;
  o.record_events = false;
  const RunResult a = simulate(two, o);
  Scenario chain = default_scenario(Example::chain);
  chain.plant.n = 2;
  chain.sim.monitor = Monitor::continuous;
  chain.observer.form = f;
  chain.control.k11 = chain_k11;
  const RunResultN b = simulate_n(chain, false);
  ea = a.summary.events;
  eb = b.summary.events;
  if (a.summary.status != RunStatus::ok || b.summary.status != RunStatus::ok) return "a run did not end ok";
  std::string why;
  // Event counts are not converged in the solver settings (docs/reconstruction.md, results:
  // 381-475 over the settings of tests/answers/event_spread.json for this run): 10 %.
  if (std::fabs(static_cast<double>(eb - ea)) > 0.1 * static_cast<double>(ea)) why += " events;";
  if (std::fabs(b.summary.max_abs_e[0] - a.summary.max_abs_e1) > 1e-6) why += " max_abs_e1;";
  if (std::fabs(b.summary.margin_e[0] - a.summary.margin_e1) > 1e-3) why += " margin_e1;";
  if (std::fabs(b.summary.margin_e[1] - a.summary.margin_e2) > 1e-2) why += " margin_e2;";
  return why;
}
}  // namespace

TEST(SimulateN, TheChainOfOrderTwoUnderContinuousMonitoringAgreesWithTheNumericalExample) {
  for (const ObserverForm f : {ObserverForm::literal, ObserverForm::implementable}) {
    long ea = 0, eb = 0;
    EXPECT_EQ(order_two_disagreement(f, 5.0, ea, eb), "");
    std::printf("observer %s: numerical (n = 2 loop) %ld events, chain n = 2 (order-n loop) %ld events\n",
                f == ObserverForm::literal ? "literal" : "implementable", ea, eb);
  }
}

TEST(SimulateN, TheOrderTwoComparisonRejectsAChainWithAnotherGain) {
  long ea = 0, eb = 0;
  EXPECT_NE(order_two_disagreement(ObserverForm::literal, 7.0, ea, eb), "");
}

TEST(SimulateN, ASolverFailureNamesItsTimeStateAndCode) {
  Scenario s = continuous(Example::motor_arm, 3, 2.0);
  s.sim.max_steps = 40;
  const RunResultN r = simulate_n(s, false);
  EXPECT_EQ(r.summary.status, RunStatus::solver_failure);
  EXPECT_NE(r.summary.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.summary.message;
  EXPECT_NE(r.summary.message.find("at t = "), std::string::npos) << r.summary.message;
  std::string why;
  EXPECT_TRUE(named_end(r.summary, why)) << why;
}

TEST(SimulateN, TheNamedEndCheckRejectsAFailureWithoutAMessageOrWithANonFiniteState) {
  SummaryN S;
  S.n = 3;
  S.status = RunStatus::zeno_guard;
  S.message = "Zeno guard";
  S.fail_t = 0.5;
  S.fail_state = {0.1, 0.2, 0.3, 0.4};
  std::string why;
  ASSERT_TRUE(named_end(S, why)) << why;
  SummaryN no_message = S;
  no_message.message.clear();
  EXPECT_FALSE(named_end(no_message, why));
  SummaryN nan_state = S;
  nan_state.fail_state[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(named_end(nan_state, why));
}

TEST(SimulateN, AZenoBurstAtAZeroCrossingOfE1EndsAtTheGuardWithANamedStatus) {
  // The motor-arm from the gentle start: the first burst at a zero crossing of e1.
  const RunResultN r = simulate_n(continuous(Example::motor_arm, 3, 2.0), false);
  EXPECT_EQ(r.summary.status, RunStatus::zeno_guard) << r.summary.message;
  ASSERT_TRUE(r.summary.min_abs_e1_at_event.has_value());
  EXPECT_LT(*r.summary.min_abs_e1_at_event, 1e-6);
  std::string why;
  EXPECT_TRUE(named_end(r.summary, why)) << why;
}

TEST(SimulateN, AZenoBurstUnderZeroThresholdsEndsAtTheGuardWithANamedStatus) {
  Scenario s = default_scenario(Example::chain);  // n = 2: configs/zeno_twin.toml on the chain
  s.sim.monitor = Monitor::continuous;
  s.trigger.mode = TriggerMode::fixed;
  s.trigger.rho = 0.0;
  s.trigger.h = 0.0;
  s.trigger.allow_zero_threshold = true;
  const RunResultN r = simulate_n(s, false);
  EXPECT_EQ(r.summary.status, RunStatus::zeno_guard) << r.summary.message;
  std::string why;
  EXPECT_TRUE(named_end(r.summary, why)) << why;
}

namespace {
/// The largest |d - d_hat| over the trajectory after t_from, relative to max |d|.
double observer_error_after(const RunResultN& r, double t_from) {
  double worst = 0.0, dmax = 0.0;
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
    dmax = std::max(dmax, std::fabs(r.trajectory.d[k]));
    if (r.trajectory.t[k] >= t_from) worst = std::max(worst, std::fabs(r.trajectory.d[k] - r.trajectory.dhat[k]));
  }
  return dmax > 0.0 ? worst / dmax : worst;
}
}  // namespace

TEST(SimulateN, TheFixedStepLoopTakesOneStepOfSimIntegrator) {
  // One sampling period of the chain of order 2: x1(Ts) = x1(0) + Ts (f1 + g1 x2) under Euler
  // (x1' does not depend on u or d), and RK4's x1(Ts) differs from it at order Ts^2.
  auto x1_after_one_step = [](FixedStepMethod m) {
    Scenario s = default_scenario(Example::chain);
    s.plant.n = 2;
    s.sim.monitor = Monitor::fixed_step;
    s.sim.integrator = m;
    s.sim.t_end = s.sim.Ts;
    s.sim.output_dt = s.sim.Ts;
    const RunResultN r = simulate_n(s, true);
    EXPECT_EQ(r.trajectory.t.size(), 2u);
    return r.trajectory.x[0].back();
  };
  Scenario s = default_scenario(Example::chain);
  s.plant.n = 2;
  const OrderNPlant P = true_plant_n(s);
  const double x[2] = {s.init.x1, s.init.x2};
  const double euler = s.init.x1 + s.sim.Ts * (P.f(1, x) + P.g(1, x) * x[1]);
  EXPECT_NEAR(x1_after_one_step(FixedStepMethod::euler), euler, 1e-15);
  EXPECT_GT(std::fabs(x1_after_one_step(FixedStepMethod::rk4) - euler), 1e-6);
}

TEST(SimulateN, AFixedStepRunEvaluatesItsLawsOncePerSampleAndItsRightHandSideFourTimesPerRk4Step) {
  Scenario s = continuous(Example::chain, 3, 0.0);  // the gentle start, then fixed-step
  s.sim.monitor = Monitor::fixed_step;
  s.sim.t_end = 40 * s.sim.Ts;
  const SummaryN S = simulate_n(s, false).summary;
  ASSERT_EQ(S.status, RunStatus::ok) << S.message;
  EXPECT_EQ(S.law_evals, 41);  // the samples k Ts, k = 0..40: u is held between them
  EXPECT_EQ(S.rhs_evals, 4 * 40);
  EXPECT_EQ(S.root_evals, 0);
}

TEST(SimulateN, AContinuousRunCountsItsEvaluationsAndRecordingAddsOnlyTheEventBrackets) {
  const Scenario s = continuous(Example::chain, 2, 2.0);
  const SummaryN a = simulate_n(s, false).summary, b = simulate_n(s, true).summary;
  ASSERT_EQ(a.status, RunStatus::ok) << a.message;
  EXPECT_GT(a.root_evals, a.events);  // each located event takes several
  EXPECT_GT(a.law_evals, a.events);
  EXPECT_GT(a.rhs_evals, a.root_evals / 2);
  EXPECT_EQ(a.root_evals, b.root_evals);
  EXPECT_EQ(a.rhs_evals, b.rhs_evals);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.worst_eq57_residual, b.worst_eq57_residual);
  // A recorded run evaluates the laws before each located event (its bracket), and that may
  // displace the kept evaluation at the event itself: at most two more per event.
  EXPECT_GE(b.law_evals, a.law_evals);
  EXPECT_LE(b.law_evals - a.law_evals, 2 * a.events);
  EXPECT_GT(b.law_evals - a.law_evals, 0);
}

TEST(SimulateN, TheImplementableFtdoTracksTheDisturbanceUnderEveryMonitor) {
  // Sampled: the chain of order 3 over 1.4 s (its runs stop where e1 first nears zero, after
  // 1.5 s under some plant solvers: docs/reconstruction.md); continuous: the chain of order 2
  // (runs of order 3 stop at the first Zeno burst, 0.56 s).
  struct Case {
    int n;
    Monitor m;
    double t_end;
  };
  for (const Case c : {Case{3, Monitor::sampled, 1.4}, Case{2, Monitor::continuous, 2.0}}) {
    Scenario s = continuous(Example::chain, c.n, c.t_end);
    s.sim.monitor = c.m;
    s.observer.form = ObserverForm::implementable;
    const RunResultN r = simulate_n(s, true);
    std::string why;
    ASSERT_TRUE(named_end(r.summary, why)) << why;
    ASSERT_EQ(r.summary.status, RunStatus::ok) << r.summary.message;
    EXPECT_LT(observer_error_after(r, 1.0), 0.1) << to_string(c.m);
  }
}

TEST(SimulateN, AnUnderGainedImplementableFtdoFailsTheTrackingCheck) {
  Scenario s = continuous(Example::chain, 3, 2.0);
  s.sim.monitor = Monitor::sampled;
  s.observer.form = ObserverForm::implementable;
  s.observer.kd = 1.0;
  const RunResultN r = simulate_n(s, true);
  ASSERT_EQ(r.summary.status, RunStatus::ok) << r.summary.message;
  EXPECT_GT(observer_error_after(r, 1.0), 0.1);
}

TEST(SimulateN, WithEventChecksDopri5FindsTheEventsItsLongStepsStepOver) {
  // The regularised chain of order 3 from the gentle start under continuous monitoring: CVODE's
  // count does not move with the tolerance (docs/performance.md, order-n event counts), while
  // dopri5's longer steps step over crossings of the condition at rtol 1e-8. With 8 samples a
  // step dopri5's count comes to within a few per cent of CVODE's.
  Scenario s = default_scenario(Example::chain);
  s.plant.n = 3;
  s.sim.monitor = Monitor::continuous;
  s.sim.Ts = 0.001;
  s.init.x2 = -4.31228524746027;  // e2(0) = 0.1
  s.control.sig_eps = 0.01;
  const SummaryN cvode = simulate_n(s, false).summary;
  s.sim.solver = Solver::dopri5;
  const SummaryN bare = simulate_n(s, false).summary;
  s.sim.event_checks = 8;
  const SummaryN checked = simulate_n(s, false).summary;
  for (const SummaryN* S : {&cvode, &bare, &checked}) ASSERT_EQ(S->status, RunStatus::ok) << S->message;
  EXPECT_EQ(bare.interior_roots, 0);
  EXPECT_GT(checked.interior_roots, 100);
  EXPECT_LT(5 * bare.events, 4 * cvode.events);
  EXPECT_LT(10 * std::labs(checked.events - cvode.events), cvode.events);
}
