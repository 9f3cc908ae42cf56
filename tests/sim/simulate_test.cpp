#include "src/sim/simulate.hpp"
#include "src/observer/reference_cache.hpp"
#include "src/scenario/components.hpp"
#include "tests/sim/mutants.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "src/control/virtual_law.hpp"
#include "src/core/error.hpp"

using namespace ftaudit::sim;
using nlohmann::json;

namespace {

std::string answers_dir() {
  const char* d = std::getenv("FTAUDIT_SOURCE_DIR");  // set by tests/sim.cmake
  return d ? std::string(d) + "/tests/answers" : "tests/answers";
}

RunOptions quiet() {
  RunOptions o;
  o.record_trajectory = false;
  o.record_events = false;
  return o;
}

json strip(json j) {
  j.erase("wall_s");
  return j;
}

// Fields compared with the answer file and their tolerances (SUNDIALS-style: a run
// matches when |x - ref| <= atol + rtol |ref|). Event counts get 3 % by default and,
// for the adaptive-solver modes, the spread over solver settings measured by
// tests/answers/event_spread.sh (docs/performance.md: they are not converged).
struct Tol {
  const char* field;
  double rtol, atol;
};
const Tol kTol[] = {{"events", 0.03, 2},
                    {"saving_percent", 0.0, 1.5},
                    {"max_abs_e1", 1e-6, 1e-9},
                    {"max_abs_e2", 1e-6, 1e-9},
                    {"margin_e1", 1e-6, 1e-9},
                    {"margin_e2", 1e-6, 1e-9},
                    {"settling_time_e1_s", 0.0, 0.03},
                    {"band_5pct_s", 0.0, 0.03},
                    {"band_1pct_s", 0.0, 0.03},
                    {"observer_settling_s", 0.0, 0.03},
                    {"max_abs_u", 1e-3, 1e-6},
                    {"ttm_updates", 0.0, 0.0}};

std::string answer_name(const Scenario& s) {
  return to_string(s.example) + "_" + to_string(s.sim.monitor) + "_" + to_string(s.trigger.mode) + ".json";
}

}  // namespace

class PaperExamples : public ::testing::TestWithParam<std::tuple<Example, Monitor, TriggerMode>> {};

TEST_P(PaperExamples, KeepTheConstraintsAndMatchTheAnswerFile) {
  const auto [ex, mon, tr] = GetParam();
  Scenario s = default_scenario(ex);
  s.sim.monitor = mon;
  s.trigger.mode = tr;
  const RunResult r = simulate(s, quiet());
  const Summary& S = r.summary;
  ASSERT_EQ(S.status, RunStatus::ok) << S.message;
  EXPECT_TRUE(S.constraints_ok);
  EXPECT_GT(S.margin_e1, 0.0);
  EXPECT_GT(S.margin_e2, 0.0);
  EXPECT_LE(S.worst_eq57_residual, 1e-9);
  if (tr == TriggerMode::ttm) {
    EXPECT_EQ(S.events, S.ttm_updates);
  }
  const json got = to_json(S);
  const std::string path = answers_dir() + "/" + answer_name(s);
  if (std::getenv("FTAUDIT_WRITE_ANSWERS")) {
    json a;
    for (const Tol& t : kTol) a[t.field] = {{"value", got[t.field]}, {"rtol", t.rtol}, {"atol", t.atol}};
    // Event counts of the adaptive solvers are not converged in the solver settings:
    // the tolerance is 1.25 x the largest deviation over tests/answers/event_spread.json
    // (written by event_spread.sh), at least the default 3 %.
    std::ifstream sp(answers_dir() + "/event_spread.json");
    const std::string key = to_string(ex) + "_" + to_string(mon) + "_" + to_string(tr);
    if (sp.good()) {
      const json spread = json::parse(sp);
      if (spread.contains(key)) {
        const double v = got["events"].get<double>();
        double dev = 0.0;
        for (const auto& n : spread[key]) dev = std::max(dev, std::fabs(n.get<double>() - v));
        const double rt = std::max(0.03, 1.25 * dev / v);
        a["events"]["rtol"] = rt;
        a["saving_percent"]["atol"] = std::max(1.5, 100.0 * (rt * v + 2.0) / got["ttm_updates"].get<double>());
      }
    }
    a["constraints_ok"] = {{"value", got["constraints_ok"]}};
    std::ofstream(path) << a.dump(2) << '\n';
    GTEST_SKIP() << "answer written to " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << "missing answer file " << path;
  const json a = json::parse(in);
  EXPECT_EQ(got["constraints_ok"], a["constraints_ok"]["value"]);
  for (const Tol& t : kTol) {
    const json& ref = a.at(t.field);
    if (ref["value"].is_null()) {
      EXPECT_TRUE(got[t.field].is_null()) << t.field << " = " << got[t.field];
      continue;
    }
    ASSERT_FALSE(got[t.field].is_null()) << t.field << " is null, answer " << ref["value"];
    const double x = got[t.field].get<double>(), v = ref["value"].get<double>();
    EXPECT_LE(std::fabs(x - v), ref["atol"].get<double>() + ref["rtol"].get<double>() * std::fabs(v))
        << t.field << ": got " << x << ", answer " << v << " (" << path << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, PaperExamples,
                         ::testing::Combine(::testing::Values(Example::numerical, Example::robot_arm),
                                            ::testing::Values(Monitor::continuous, Monitor::sampled,
                                                              Monitor::fixed_step),
                                            ::testing::Values(TriggerMode::aetm, TriggerMode::fixed, TriggerMode::ttm)),
                         [](const ::testing::TestParamInfo<PaperExamples::ParamType>& pi) {
                           std::string m = to_string(std::get<1>(pi.param));
                           std::replace(m.begin(), m.end(), '-', '_');
                           std::string e = to_string(std::get<0>(pi.param));
                           std::replace(e.begin(), e.end(), '-', '_');
                           return e + "_" + m + "_" + to_string(std::get<2>(pi.param));
                         });

// --- self-consistency of the reconstruction --------------------------------------

namespace {
struct FdCheck {
  double worst_v1 = 0.0, worst_v2 = 0.0;
  int points = 0;
};

// Along a finely recorded trajectory: V1' and V2' by a 4th-order central difference
// of V1(e1(t)), V2(e2(t)) against eqs. 33 and 56 evaluated on the recorded state.
// Points within 3h of an event (u jumps) or with |e1| < 2e-3 or a sign change of e1
// inside the stencil (alpha_1 is only Hoelder there, sig^{0.7}) are skipped.
FdCheck fd_check(bool flip_alpha1) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.t_end = 2.0;
  s.sim.output_dt = 1e-4;
  s.sim.rtol = 1e-11;
  s.sim.atol = 1e-13;
  RunOptions o;
  const RunResult r = flip_alpha1 ? simulate(s, o, mutants::flipped_alpha1_young_sign(s)) : simulate(s, o);
  EXPECT_EQ(r.summary.status, RunStatus::ok) << r.summary.message;
  VirtualLaw L = make_law(s);
  if (flip_alpha1) L.young_sign = +1.0;
  const auto& T = r.trajectory;
  const double h = s.sim.output_dt;
  std::vector<double> ev;
  for (const auto& e : r.events) ev.push_back(e.t);
  FdCheck c;
  for (std::size_t i = 2; i + 2 < T.t.size(); ++i) {
    const double t = T.t[i];
    auto it = std::lower_bound(ev.begin(), ev.end(), t - 3 * h);
    if (it != ev.end() && *it <= t + 3 * h) continue;
    if (std::fabs(T.e1[i]) < 2e-3 || T.e1[i - 2] * T.e1[i + 2] <= 0.0) continue;
    auto fd = [&](auto V) { return (-V(i + 2) + 8 * V(i + 1) - 8 * V(i - 1) + V(i - 2)) / (12 * h); };
    const double dV1 = fd([&](std::size_t k) { return L.b1.V(T.e1[k]); });
    const double dV2 = fd([&](std::size_t k) { return L.b2.V(T.e2[k]); });
    const auto E = L.eval(t, T.x1[i], T.x2[i], T.dhat[i]);
    const double e33 = L.eq33(E);  // the paper's expression, never mutated
    const Plant P = true_plant(s);
    const double u = T.u[i];
    const double e56_V2 =
        E.Omega2 * E.e2 * (P.f2(T.x1[i], T.x2[i]) + P.g2(T.x1[i], T.x2[i]) * u + T.d[i] - E.alpha1_dot);
    c.worst_v1 = std::max(c.worst_v1, std::fabs(dV1 - e33) / (1.0 + std::fabs(e33)));
    c.worst_v2 = std::max(c.worst_v2, std::fabs(dV2 - e56_V2) / (1.0 + std::fabs(e56_V2)));
    ++c.points;
  }
  return c;
}
}  // namespace

TEST(SelfConsistency, VDotAlongTheSimulatedTrajectoryAgreesWithEqs33And56) {
  const FdCheck c = fd_check(false);
  RecordProperty("worst_v1", std::to_string(c.worst_v1));
  RecordProperty("worst_v2", std::to_string(c.worst_v2));
  std::printf("FD check: %d points, worst relative |V1' - eq.33| %.3g, |V2' - eq.56| %.3g\n", c.points, c.worst_v1,
              c.worst_v2);
  EXPECT_GT(c.points, 2000);
  EXPECT_LT(c.worst_v1, 1e-6);  // measured 8e-9 (4th-order FD, h = 1e-4, rtol 1e-11)
  EXPECT_LT(c.worst_v2, 1e-6);  // measured 1.1e-8
}

TEST(SelfConsistency, MutatedTwinWithAFlippedSignInAlpha1IsRejected) {
  const FdCheck c = fd_check(true);
  EXPECT_GT(c.worst_v1, 1e-2);  // the check that passes above must fail here
}

TEST(SelfConsistency, InRunResidualsOfEqs33And56AreRoundingLevel) {
  Scenario s = default_scenario(Example::numerical);
  RunOptions o = quiet();
  o.check_consistency = true;
  const Summary S = simulate(s, o).summary;
  ASSERT_EQ(S.status, RunStatus::ok);
  EXPECT_LT(S.worst_eq33_residual, 1e-10);
  EXPECT_LT(S.worst_eq56_residual, 1e-8);
  EXPECT_LE(S.worst_eq57_residual, 1e-9);
  const Summary M = simulate(s, o, mutants::flipped_alpha1_young_sign(s)).summary;
  EXPECT_GT(M.worst_eq33_residual, 1e-3);
}

TEST(SelfConsistency, Eq57HoldsWhereTheTriggerHoldsAndFailsForTheMutatedUbar) {
  Scenario s = default_scenario(Example::numerical);
  RunOptions o = quiet();
  EXPECT_LE(simulate(s, o).summary.worst_eq57_residual, 1e-9);
  EXPECT_GT(simulate(s, o, mutants::flipped_ubar_cross_sign(s)).summary.worst_eq57_residual, 1e-6);
}

// --- guards, failures, determinism ----------------------------------------------

TEST(Simulate, ZeroThresholdTwinIsStoppedByTheZenoGuard) {
  Scenario s = default_scenario(Example::numerical);
  s.trigger.mode = TriggerMode::fixed;
  s.trigger.rho = 0.0;
  s.trigger.h = 0.0;
  s.trigger.allow_zero_threshold = true;
  const Summary S = simulate(s, quiet()).summary;
  EXPECT_EQ(S.status, RunStatus::zeno_guard);
  EXPECT_NE(S.message.find("Zeno"), std::string::npos);
  s.sim.monitor = Monitor::sampled;  // sampled: at most one update per sample, no Zeno
  const Summary T = simulate(s, quiet()).summary;
  EXPECT_EQ(T.status, RunStatus::ok);
  EXPECT_EQ(T.events, T.ttm_updates);
}

TEST(Simulate, SolverFailureComesBackAsStatusAndRaisesWithTheNamedCode) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.max_steps = 30;
  const RunResult r = simulate(s, quiet());
  EXPECT_EQ(r.summary.status, RunStatus::solver_failure);
  EXPECT_EQ(r.summary.cvode_code_name, "CV_TOO_MUCH_WORK");
  EXPECT_EQ(r.summary.fail_state.size(), 3u);
  try {
    raise_if_failed(r);
    ADD_FAILURE() << "no throw";
  } catch (const ftaudit::SolverFailure& e) {
    EXPECT_EQ(e.code_name(), "CV_TOO_MUCH_WORK");
    EXPECT_GT(e.t(), 0.0);
    EXPECT_EQ(e.state().size(), 3u);
  }
}

TEST(Simulate, AnObserverFailureComesBackWithItsIntegratorsCodeName) {
  // the split FTDO's own budget: which integrator failed is in the name (CV_* or RADAU5_*)
  for (ObserverSolver os : {ObserverSolver::cvode, ObserverSolver::radau5}) {
    Scenario s = default_scenario(Example::numerical);
    s.sim.observer_solver = os;
    s.sim.solver = Solver::dopri5;  // no CVODE plant steps: the plant takes few steps
    s.sim.max_steps = 40;
    const Summary S = simulate(s, quiet()).summary;
    EXPECT_EQ(S.status, RunStatus::solver_failure);
    const std::string prefix = os == ObserverSolver::cvode ? "CV_" : "RADAU5_";
    EXPECT_EQ(S.cvode_code_name.rfind(prefix, 0), 0u) << S.cvode_code_name;
    EXPECT_NE(S.cvode_code_name.find("TOO_MUCH_WORK"), std::string::npos) << S.cvode_code_name;
    EXPECT_EQ(S.fail_state.size(), 3u);
  }
}

// sim.trig = libmvec (<= 4 ulp trigonometry, src/core/vector_trig.hpp) moves a continuously
// monitored run at the rounding level only (both examples, the fast settings), and the
// summary says which functions were used. Sampled monitoring is not continuous in rounding:
// a sample where the condition is within an ulp of 0 fires or not, and the event sequences
// part (numerical example: 292 vs 281 events); there only the counts stay within 10 %.
TEST(Simulate, VectorTrigonometryAgreesWithLibmToRoundingAndIsNamedInTheSummary) {
  for (Example ex : {Example::numerical, Example::robot_arm})
    for (Monitor m : {Monitor::continuous, Monitor::sampled}) {
      Scenario s = default_scenario(ex);
      s.sim.monitor = m;
      s.sim.solver = Solver::dopri5;
      s.sim.observer_solver = ObserverSolver::radau5;
      const Summary a = simulate(s, quiet()).summary;
      s.sim.trig = ftaudit::TrigMath::libmvec;
      const Summary b = simulate(s, quiet()).summary;
      SCOPED_TRACE(std::string(ex == Example::numerical ? "numerical" : "robot-arm") +
                   (m == Monitor::continuous ? " continuous" : " sampled"));
      ASSERT_EQ(a.status, RunStatus::ok);
      ASSERT_EQ(b.status, RunStatus::ok);
      EXPECT_EQ(a.trig_math, "libm");
      EXPECT_EQ(b.trig_math, ftaudit::libmvec_available() ? "libmvec" : "libm");
      EXPECT_TRUE(a.constraints_ok && b.constraints_ok);
      if (m == Monitor::sampled) {
        EXPECT_NEAR(static_cast<double>(a.events), static_cast<double>(b.events), 0.1 * static_cast<double>(a.events));
        continue;
      }
      EXPECT_EQ(a.events, b.events);
      EXPECT_NEAR(a.max_abs_e1, b.max_abs_e1, 1e-9);
      EXPECT_NEAR(a.max_abs_e2, b.max_abs_e2, 1e-7 * (1 + a.max_abs_e2));
      EXPECT_NEAR(a.max_abs_u, b.max_abs_u, 1e-6 * (1 + a.max_abs_u));
      ASSERT_TRUE(a.min_inter_event_s && b.min_inter_event_s);
      EXPECT_NEAR(*a.min_inter_event_s, *b.min_inter_event_s, 1e-6 * *a.min_inter_event_s);
      EXPECT_EQ(a.settling_time_e1_s, b.settling_time_e1_s);
      EXPECT_EQ(a.observer_settling_s, b.observer_settling_s);
    }
}

TEST(Simulate, ReachingTheBarrierStopsTheRunAndReportsTheViolation) {
  Scenario s = default_scenario(Example::numerical);
  s.trigger.mode = TriggerMode::fixed;
  s.trigger.h = 1e300;  // the first control is held until e2 hits the barrier
  const Summary S = simulate(s, quiet()).summary;
  EXPECT_EQ(S.status, RunStatus::non_finite);
  EXPECT_FALSE(S.constraints_ok);
  EXPECT_NE(S.message.find("barrier"), std::string::npos);
  EXPECT_LT(S.t_final, 1.0);
}

TEST(Simulate, InvalidScenarioIsRejectedBeforeAnyWork) {
  Scenario s = default_scenario(Example::numerical);
  s.control.v = 1.5;
  EXPECT_THROW(simulate(s), ftaudit::InvalidParameter);
}

TEST(Simulate, SameInputsGiveTheSameBytesSequentiallyAndConcurrently) {
  std::vector<Scenario> ss;
  for (Example ex : {Example::numerical, Example::robot_arm})
    for (Monitor m : {Monitor::continuous, Monitor::sampled}) {
      Scenario s = default_scenario(ex);
      s.sim.monitor = m;
      s.sim.t_end = 5.0;
      ss.push_back(s);
    }
  std::vector<std::string> seq(ss.size()), par(ss.size());
  for (std::size_t i = 0; i < ss.size(); ++i) seq[i] = strip(to_json(simulate(ss[i], quiet()).summary)).dump();
  std::vector<std::thread> th;
  for (std::size_t w = 0; w < 2; ++w)
    th.emplace_back([&, w] {
      for (std::size_t i = w; i < ss.size(); i += 2) par[i] = strip(to_json(simulate(ss[i], quiet()).summary)).dump();
    });
  for (auto& t : th) t.join();
  EXPECT_EQ(seq, par);
  EXPECT_EQ(seq[0], strip(to_json(simulate(ss[0], quiet()).summary)).dump());
}

// Where two runs' results first differ: the summary (without wall_s), a trajectory column
// or an event, bit for bit; "" when they are the same.
std::string first_difference(const RunResult& a, const RunResult& b) {
  const std::string sa = strip(to_json(a.summary)).dump(), sb = strip(to_json(b.summary)).dump();
  if (sa != sb) return "summary: " + sa + "\n  vs " + sb;
  const Trajectory &A = a.trajectory, &B = b.trajectory;
  using Col = std::vector<double> Trajectory::*;
  const std::pair<const char*, Col> cols[] = {
      {"t", &Trajectory::t},   {"x1", &Trajectory::x1},       {"x2", &Trajectory::x2}, {"xd", &Trajectory::xd},
      {"e1", &Trajectory::e1}, {"e2", &Trajectory::e2},       {"d", &Trajectory::d},   {"dhat", &Trajectory::dhat},
      {"u", &Trajectory::u},   {"varpi", &Trajectory::varpi}, {"V", &Trajectory::V}};
  for (const auto& [name, col] : cols) {
    const auto &va = A.*col, &vb = B.*col;
    if (va.size() != vb.size())
      return std::string("trajectory.") + name + ": " + std::to_string(va.size()) + " vs " + std::to_string(vb.size()) +
             " points";
    for (std::size_t i = 0; i < va.size(); ++i)
      if (std::memcmp(&va[i], &vb[i], sizeof(double)) != 0) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "trajectory.%s[%zu]: %.17g vs %.17g", name, i, va[i], vb[i]);
        return buf;
      }
  }
  if (a.events.size() != b.events.size())
    return "events: " + std::to_string(a.events.size()) + " vs " + std::to_string(b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k) {
    const Event &x = a.events[k], &y = b.events[k];
    if (std::memcmp(&x.t, &y.t, sizeof(double)) != 0 || std::memcmp(&x.u, &y.u, sizeof(double)) != 0 ||
        x.inter_event_s != y.inter_event_s)
      return "events[" + std::to_string(k) + "]";
  }
  return "";
}

// RunOptions::threads = 2 hands the output grid to a second thread; nothing a run gives may
// change: both examples, continuous and sampled monitoring (with grid points between the
// samples), both solver families, the implementable observer, TTM, a recorded trajectory.
TEST(Simulate, TheGridWorkerGivesTheSameBytesAsOneThread) {
  struct Case {
    Example ex;
    Monitor m;
    bool fast;
    double output_dt;
    ObserverForm form;
    TriggerMode tr;
  };
  const Case cases[] = {
      {Example::numerical, Monitor::continuous, true, 0.01, ObserverForm::literal, TriggerMode::aetm},
      {Example::numerical, Monitor::continuous, false, 0.01, ObserverForm::literal, TriggerMode::aetm},
      {Example::robot_arm, Monitor::continuous, true, 0.01, ObserverForm::literal, TriggerMode::aetm},
      {Example::numerical, Monitor::sampled, true, 0.005, ObserverForm::literal, TriggerMode::aetm},
      {Example::robot_arm, Monitor::sampled, false, 0.01, ObserverForm::literal, TriggerMode::ttm},
      {Example::numerical, Monitor::continuous, false, 0.01, ObserverForm::implementable, TriggerMode::fixed},
  };
  for (const Case& c : cases) {
    Scenario s = default_scenario(c.ex);
    s.sim.monitor = c.m;
    s.sim.t_end = 8.0;
    s.sim.output_dt = c.output_dt;
    s.observer.form = c.form;
    s.trigger.mode = c.tr;
    if (c.fast) {
      s.sim.solver = Solver::dopri5;
      s.sim.observer_solver = ObserverSolver::radau5;
    }
    SCOPED_TRACE(to_string(c.ex) + " " + to_string(c.m) + (c.fast ? " dopri5+radau5" : " cvode") + " " +
                 to_string(c.tr));
    RunOptions one, two;
    two.threads = 2;
    const RunResult a = simulate(s, one), b = simulate(s, two);
    ASSERT_EQ(a.summary.status, RunStatus::ok);
    EXPECT_GT(a.trajectory.t.size(), 800u);
    EXPECT_EQ(first_difference(a, b), "");
  }
}

// Runs that fail give the same result on two threads: the observer's step budget (its
// integration is then on the worker), the plant solver's budget, the barrier.
TEST(Simulate, FailingRunsGiveTheSameResultWithTheGridWorker) {
  std::vector<std::pair<std::string, Scenario>> cases;
  for (ObserverSolver os : {ObserverSolver::cvode, ObserverSolver::radau5}) {
    Scenario s = default_scenario(Example::numerical);
    s.sim.observer_solver = os;
    s.sim.solver = Solver::dopri5;
    s.sim.max_steps = 40;
    cases.emplace_back(std::string("observer budget, ") + (os == ObserverSolver::cvode ? "cvode" : "radau5"), s);
  }
  {
    Scenario s = default_scenario(Example::numerical);
    s.sim.max_steps = 30;
    cases.emplace_back("plant budget, cvode", s);
  }
  {
    Scenario s = default_scenario(Example::numerical);
    s.trigger.mode = TriggerMode::fixed;
    s.trigger.h = 1e300;
    cases.emplace_back("barrier", s);
  }
  for (const auto& [name, s] : cases) {
    SCOPED_TRACE(name);
    RunOptions two;
    two.threads = 2;
    const RunResult a = simulate(s), b = simulate(s, two);
    EXPECT_NE(a.summary.status, RunStatus::ok);
    EXPECT_EQ(first_difference(a, b), "");
  }
}

// A grid point the run stops at (the mutation makes the grid points after t = 1 s unusable):
// the worker meets it, the loop stops, and simulate() runs again on one thread, so the result
// is the sequential one. Its twin returns the two-thread attempt as it is, which must differ
// (the worker does not report; the loop ran on past the point): the comparison can fail.
TEST(Simulate, ARunThatStopsAtAGridPointGivesTheSequentialResultWithTheGridWorker) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.solver = Solver::dopri5;
  s.sim.observer_solver = ObserverSolver::radau5;
  const RunParts mutant = mutants::unusable_grid_point(s);
  RunOptions one;
  RunOptions two = one;
  two.threads = 2;
  const RunResult a = simulate(s, one, mutant), b = simulate(s, two, mutant);
  EXPECT_EQ(a.summary.status, RunStatus::non_finite);
  EXPECT_NE(a.summary.message.find("unusable_grid_point"), std::string::npos) << a.summary.message;
  EXPECT_NEAR(a.summary.fail_t, 1.01, 1e-12);
  EXPECT_EQ(first_difference(a, b), "");
  bool worker_failed = false;
  const RunResult c = simulate_attempt(s, two, mutant, worker_failed);
  EXPECT_TRUE(worker_failed);
  EXPECT_NE(first_difference(a, c), "");
  EXPECT_EQ(c.summary.status, RunStatus::ok);  // what the re-run repairs: nobody reported the point
}

TEST(Simulate, ThreadsOtherThanOneOrTwoAreRejectedBeforeAnyWork) {
  for (int n : {0, 3, -1}) {
    RunOptions o;
    o.threads = n;
    try {
      simulate(default_scenario(Example::numerical), o);
      ADD_FAILURE() << "no throw for threads = " << n;
    } catch (const ftaudit::InvalidParameter& e) {
      EXPECT_EQ(e.field(), "threads");
      EXPECT_EQ(e.value(), std::to_string(n));
      EXPECT_EQ(e.allowed(), "1 or 2");
    }
  }
}

TEST(Simulate, TrajectoryIsOnAUniformGridAndEventsCarryInterEventTimes) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.t_end = 2.0;
  s.sim.output_dt = 0.05;
  const RunResult r = simulate(s);
  ASSERT_EQ(r.trajectory.t.size(), 41u);
  for (std::size_t i = 0; i < r.trajectory.t.size(); ++i)
    EXPECT_NEAR(r.trajectory.t[i], 0.05 * static_cast<double>(i), 1e-12);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.front().t, 0.0);
  EXPECT_FALSE(r.events.front().inter_event_s.has_value());
  for (std::size_t k = 1; k < r.events.size(); ++k)
    EXPECT_DOUBLE_EQ(*r.events[k].inter_event_s, r.events[k].t - r.events[k - 1].t);
  EXPECT_EQ(static_cast<long>(r.events.size()), r.summary.events);
}

TEST(Simulate, BaselineDesignsAndTheImplementableObserverRun) {
  Scenario s = default_scenario(Example::numerical);
  s.control.design = Design::finite_time;
  const Summary F = simulate(s, quiet()).summary;
  EXPECT_EQ(F.status, RunStatus::ok) << F.message;
  EXPECT_TRUE(F.constraints_ok);
  s = default_scenario(Example::numerical);
  s.observer.form = ObserverForm::implementable;
  const RunResult r = simulate(s);
  EXPECT_EQ(r.summary.status, RunStatus::ok) << r.summary.message;
  // after the transient the implementable estimate tracks d to within 10 % of max|d|
  const auto& T = r.trajectory;
  double worst = 0.0;
  for (std::size_t i = 0; i < T.t.size(); ++i)
    if (T.t[i] > 2.0) worst = std::max(worst, std::fabs(T.d[i] - T.dhat[i]));
  EXPECT_LT(worst, 0.1 * r.summary.max_abs_d);
}

TEST(Simulate, NaiveBaselineAgreesWithTheOptimisedLoop) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.t_end = 5.0;
  RunOptions o = quiet();
  const Summary a = simulate(s, o).summary;
  o.naive_baseline = true;
  const Summary b = simulate(s, o).summary;
  ASSERT_EQ(b.status, RunStatus::ok);
  EXPECT_NEAR(a.max_abs_e2, b.max_abs_e2, 1e-6);
  // Event counts are not converged quantities (bursts at e1 = 0 crossings, see
  // docs/reconstruction.md): only require the same order.
  EXPECT_NEAR(static_cast<double>(a.events), static_cast<double>(b.events), 0.25 * static_cast<double>(a.events));
  EXPECT_NEAR(a.max_abs_u, b.max_abs_u, 1e-6 * a.max_abs_u);
}

// --- the sweep's solver settings ------------------------------------------------

// Both restart-free one-step solvers (dopri5 is the sweep default, montecarlo::apply_sweep_defaults).
class SweepSettings : public ::testing::TestWithParam<Solver> {};

TEST_P(SweepSettings, ASharedReferenceGivesTheBitsAPrivateOneGives) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.monitor = Monitor::sampled;
  s.sim.solver = GetParam();
  s.sim.observer_splice = true;
  s.init.dhat = 0.4;
  ObserverReferenceCache cache;
  RunOptions shared = quiet();
  shared.observer_cache = &cache;
  const json a = strip(to_json(simulate(s, quiet()).summary));
  const json b = strip(to_json(simulate(s, shared).summary));
  const json c = strip(to_json(simulate(s, shared).summary));  // cached reference reused
  EXPECT_EQ(a, b);
  EXPECT_EQ(b, c);
  ASSERT_FALSE(a["observer_splice_s"].is_null());
  EXPECT_LT(a["observer_splice_s"].get<double>(), 1.0);
  EXPECT_EQ(a["plant_solver"], GetParam() == Solver::erk ? "erk" : "dopri5");
}

TEST_P(SweepSettings, WithTheSpliceAgreesWithTheReferenceSolverOnTheConvergedMetrics) {
  Scenario s = default_scenario(Example::numerical);
  s.sim.monitor = Monitor::sampled;
  s.init.x1 = 0.3;
  s.init.dhat = -0.5;
  const Summary ref = simulate(s, quiet()).summary;  // CVODE, no splice
  s.sim.solver = GetParam();
  s.sim.observer_splice = true;
  const Summary fast = simulate(s, quiet()).summary;
  ASSERT_EQ(ref.status, RunStatus::ok);
  ASSERT_EQ(fast.status, RunStatus::ok);
  EXPECT_EQ(ref.plant_solver, "cvode-adams");
  EXPECT_NEAR(fast.margin_e1, ref.margin_e1, 1e-6);
  EXPECT_NEAR(fast.margin_e2, ref.margin_e2, 1e-6);
  EXPECT_NEAR(fast.max_abs_u, ref.max_abs_u, 1e-3 * ref.max_abs_u);
  ASSERT_TRUE(fast.band_1pct_s && ref.band_1pct_s);
  EXPECT_NEAR(*fast.band_1pct_s, *ref.band_1pct_s, 0.03);
  ASSERT_TRUE(fast.observer_settling_s && ref.observer_settling_s);
  EXPECT_NEAR(*fast.observer_settling_s, *ref.observer_settling_s, 0.011);
  // event counts: within the measured solver spread (tests/answers/event_spread.json)
  EXPECT_NEAR(static_cast<double>(fast.events), static_cast<double>(ref.events),
              0.25 * static_cast<double>(ref.events));
}

INSTANTIATE_TEST_SUITE_P(OneStepSolvers, SweepSettings, ::testing::Values(Solver::erk, Solver::dopri5),
                         [](const ::testing::TestParamInfo<Solver>& i) {
                           return std::string(i.param == Solver::erk ? "erk" : "dopri5");
                         });

TEST(StructuralZenoEvidence, TransversalCrossingsOfE1AreCountedAndAbsentBeforeTheFirstCrossing) {
  Scenario s = default_scenario(Example::numerical);
  const Summary full = simulate(s, quiet()).summary;
  ASSERT_EQ(full.status, RunStatus::ok);
  EXPECT_GT(full.e1_transversal_crossings, 5);  // e1 changes sign repeatedly while it converges
  s.sim.t_end = 0.05;                           // e1(0) = 0.6: no crossing yet
  const Summary early = simulate(s, quiet()).summary;
  EXPECT_EQ(early.e1_transversal_crossings, 0);
}

TEST(EventChecks, TheConditionsSpikesAtTheZeroCrossingsOfE1AreEventsTheStepEndsStepOver) {
  // Continuous monitoring of the paper's run: CVODE's step-end sign test steps over the
  // condition's spikes where e1 crosses zero (alpha_1' ~ |e1|^{r(v-1)} is unbounded there).
  // With the condition sampled inside each step (sim.event_checks) they are events, more of
  // them, closer together; with enough samples an event lands on e1 = 0, where the control is
  // infinite, and the run stops there (the paper's design is not defined at that instant).
  Scenario s = default_scenario(Example::numerical);
  const Summary bare = simulate(s, quiet()).summary;
  ASSERT_EQ(bare.status, RunStatus::ok);
  EXPECT_EQ(bare.interior_roots, 0);
  EXPECT_FALSE(to_json(bare).contains("interior_roots"));  // the opt-in's count only when used
  s.sim.event_checks = 4;
  const Summary four = simulate(s, quiet()).summary;
  ASSERT_EQ(four.status, RunStatus::ok) << four.message;
  EXPECT_GT(four.interior_roots, 10);
  EXPECT_GT(four.events, bare.events + four.interior_roots / 2);
  EXPECT_EQ(to_json(four)["interior_roots"], four.interior_roots);
  ASSERT_TRUE(four.min_inter_event_s && bare.min_inter_event_s);
  EXPECT_LT(*four.min_inter_event_s, 1e-3 * *bare.min_inter_event_s);
  s.sim.event_checks = 32;
  const Summary many = simulate(s, quiet()).summary;
  EXPECT_NE(many.status, RunStatus::ok);
  EXPECT_LT(many.fail_t, s.sim.t_end);
}
