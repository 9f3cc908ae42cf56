// Continuous monitoring of the order-n loop (src/sim/simulate_n.hpp), with the event machinery
// of the n = 2 loop (src/sim/adaptive_driver.cpp): the plant solver of sim.solver integrates
// ClosedLoopN under the held u with the barrier margins of e_1..e_n and the event condition as
// root functions (and, under the AETM, the thresholds' switches). At each step, the grid
// points k Ts inside it are evaluated from the solver's interpolant, in time order, before a
// root found in it is acted on: a root of the condition is an event (u = varpi there, the
// solver restarts: CVodeReInit / ERKStepReset / the dopri5 step proposed last), a root of a
// margin stops the run at the barrier. trigger.mode = ttm updates at every k Ts instead.
// Zeno bursts end at the guards of ControlUpdates (sim.zeno_max_events in sim.zeno_window,
// sim.max_events); a solver failure names its time, state and code.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <cvode/cvode.h>

#include "src/sim/loop_n.hpp"
#include "src/sim/sample_grid.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim::detail {
namespace {

PlantSolverKind solver_of(const Scenario& s) {
  if (s.sim.solver == Solver::dopri5) return PlantSolverKind::dopri5;
  if (s.sim.solver == Solver::erk) return PlantSolverKind::erk;
  // lmm = auto: Adams for the plant alone, BDF for the stiff implementable FTDO (as for n = 2).
  const bool bdf =
      s.sim.lmm == Lmm::bdf || (s.sim.lmm == Lmm::automatic && s.observer.form == ObserverForm::implementable);
  return bdf ? PlantSolverKind::cvode_bdf : PlantSolverKind::cvode_adams;
}

}  // namespace

bool LoopN::solver_ok(int flag, const char* what, double t, const double* y, const PlantSolver& ps) {
  if (cvode_ok(flag)) return true;
  const std::string& m = ps.message();
  if (!failed_) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " at t = %.17g", t);
    fail(RunStatus::solver_failure,
         std::string(what) + " returned " + ps.code_name(flag) + buf + (m.empty() ? "" : " (" + m + ")"), t, y);
  }
  return false;
}

void LoopN::run_continuous(SUNContext ctx) {
  const bool event = s_.sim.monitor == Monitor::continuous && s_.trigger.mode != TriggerMode::ttm;
  const int ny = sys_.ny();
  State y = x_, yq{};
  const double Ts = s_.sim.Ts, t_end = s_.sim.t_end;
  const long N = last_grid_index(Ts, t_end);
  PlantSolverSettings ps;
  ps.kind = solver_of(s_);
  ps.n = ny;
  ps.root_directions.assign(static_cast<std::size_t>(truth_.n), -1);
  if (event) ps.root_directions.push_back(+1);
  ps.switches = sys_.nswitches();
  ps.rtol = s_.sim.rtol;
  ps.atol = s_.sim.atol;
  ps.max_steps = s_.sim.max_steps;
  // t = 0: the grid point and the first update.
  const auto D0 = observe(0.0, y.data(), At::sample);
  if (!D0 || !fire(0.0, D0->varpi, y.data())) return;
  if (record_) out_.trajectory.u.push_back(sys_.u());
  std::unique_ptr<PlantSolver> solver = parts_.solver ? parts_.solver(ps, sys_, ctx) : make_plant_solver(ps, sys_, ctx);
  PlantSolver& S = *solver;
  auto done = [&] { steps_ += S.steps(); };
  if (!solver_ok(S.init(0.0, y.data()), "solver init", 0.0, y.data(), S)) return done();
  long k = 1;
  double tr = 0.0, t_restart = 0.0;
  std::array<int, ClosedLoopN::kMaxY + 1> found{};
  while (k <= N) {
    const int flag = S.step(t_end, tr);
    double* ys = S.y();
    if (!sys_.message().empty()) fail(RunStatus::solver_failure, sys_.message(), tr, ys);  // the FTDO track
    if (failed_) return done();
    if (!solver_ok(flag, "step", tr, ys, S)) return done();
    bool restarted = false;
    while (k <= N && static_cast<double>(k) * Ts <= tr) {  // the grid points in the step
      const double tq = static_cast<double>(k) * Ts;
      if (!solver_ok(S.dense(tq, yq.data()), "dense output", tq, ys, S)) return done();
      const auto D = observe(tq, yq.data(), At::sample);
      if (!D) return done();
      const bool update = !event && k < N;  // time-triggered: an update at every k Ts
      if (update && !fire(tq, D->varpi, yq.data())) return done();
      if (record_) out_.trajectory.u.push_back(sys_.u());
      ++k;
      if (update) {
        t_restart = tq;
        if (!solver_ok(S.restart(tq, yq.data()), "restart", tq, yq.data(), S)) return done();
        restarted = true;
        break;
      }
    }
    if (restarted || k > N || flag != CV_ROOT_RETURN) continue;
    if (!solver_ok(S.root_info(found.data()), "root_info", tr, ys, S)) return done();
    for (int i = 1; i <= truth_.n; ++i)
      if (found[static_cast<std::size_t>(i - 1)]) {
        out_.summary.constraints_ok = false;
        const BacksteppingN::Eval E = law_.eval(tr, ys, 0.0);
        const auto ki = static_cast<std::size_t>(i - 1);
        out_.summary.margin_e[ki] = std::min(out_.summary.margin_e[ki], law_.step(i).b.margin(E.e[ki]));
        char buf[160];
        std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) between grid points", i, i, E.e[ki]);
        fail(RunStatus::non_finite, buf, tr, ys);
        return done();
      }
    // An event: the condition just before it (u held) and at it, then u = varpi.
    std::copy(ys, ys + ny, y.begin());
    EventBracket br{tr, std::numeric_limits<double>::quiet_NaN(), 0.0};
    const double tb = tr - kEventBracket_s;
    double dh = 0.0;
    if (tb >= t_restart && cvode_ok(S.dense(tb, yq.data())) && sys_.dhat(tb, yq.data(), dh))
      br.before = sys_.see(tb, yq.data(), dh).D.cond;
    const auto D = observe(tr, y.data(), At::event);
    if (!D) return done();
    br.at = D->cond;
    if (record_) out_.brackets.push_back(br);
    if (!fire(tr, D->varpi, y.data())) return done();
    if (record_) out_.trajectory.u.push_back(sys_.u());
    t_restart = tr;
    if (!solver_ok(S.restart(tr, y.data()), "restart", tr, y.data(), S)) return done();
  }
  done();
}

}  // namespace ftaudit::sim::detail
