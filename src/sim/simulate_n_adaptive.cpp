// Sampled and continuous monitoring of the order-n loop (src/sim/simulate_n.hpp) on the event
// loop of every adaptively integrated run (src/sim/event_driver.hpp): the plant solver of
// sim.solver integrates ClosedLoopN under the held u with the barrier margins of e_1..e_n as
// root functions (a root stops the run at the barrier). Under sampled monitoring eq. 47's
// condition is checked at every k Ts and an update restarts the solver there; under continuous
// monitoring the condition is a root function too (and, under the AETM, the thresholds'
// switches), a root of it is an event (u = varpi there, the solver restarts: CVodeReInit /
// ERKStepReset / the dopri5 step proposed last). trigger.mode = ttm updates at every k Ts under
// either monitor. The metrics and the trajectory are taken at the output grid (sim.output_dt),
// the sampling instants and every event. Zeno bursts end at the guards of ControlUpdates
// (sim.zeno_max_events in sim.zeno_window, sim.max_events); a solver failure names its time,
// state and code.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "src/sim/event_driver.hpp"
#include "src/sim/loop_n.hpp"
#include "src/sim/output_schedule.hpp"
#include "src/sim/track_setup.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim::detail {

bool LoopN::solver_ok(int flag, const char* what, double t, const double* y, const PlantSolver& ps) {
  if (cvode_ok(flag)) return true;
  if (!failed_) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " at t = %.17g", t);
    fail(RunStatus::solver_failure, failure_text(ps, flag, what, buf), t, y);
  }
  return false;
}

/// The loop of order n as the event loop sees it (src/sim/event_driver.hpp).
class DrivenN final : public DrivenLoop {
 public:
  DrivenN(LoopN& L, PlantSolver& S) : L_(L), S_(S) {}
  bool step_ok(double tr, const double* y) override {
    if (!L_.sys_.message().empty()) L_.fail(RunStatus::solver_failure, L_.sys_.message(), tr, y);  // the FTDO track
    return !L_.failed_;
  }
  Next at_query(const Query& q, const double* y) override;
  Next at_root(double tr, const double* y, const int* found) override;
  void solver_failed(int flag, const char* what, double t, const double* y) override {
    L_.solver_ok(flag, what, t, y, S_);
  }

 private:
  LoopN& L_;
  PlantSolver& S_;
  double t_restart_ = 0.0;  // the last restart (the bracket before an event stays after it)
};

DrivenLoop::Next DrivenN::at_query(const Query& q, const double* y) {
  const auto D = L_.observe(q.t, y, LoopN::At::sample);
  if (!D) return Next::stop;
  // A sampling instant (sampled monitoring, or ttm): ttm updates there, the event trigger where
  // eq. 47's condition holds.
  const bool update = q.sample && !q.last && (L_.s_.trigger.mode == TriggerMode::ttm || D->cond >= 0.0);
  if (update && !L_.fire(q.t, D->varpi, y)) return Next::stop;
  if (L_.record_) L_.out_.trajectory.u.push_back(L_.sys_.u());
  if (!update) return Next::go;
  t_restart_ = q.t;
  return Next::restart;
}

DrivenLoop::Next DrivenN::at_root(double tr, const double* y, const int* found) {
  for (int i = 1; i <= L_.truth_.n; ++i)
    if (found[i - 1]) {
      L_.out_.summary.constraints_ok = false;
      const BacksteppingN::Values& e = L_.sys_.errors(tr, y);
      const auto ki = static_cast<std::size_t>(i - 1);
      L_.out_.summary.margin_e[ki] = std::min(L_.out_.summary.margin_e[ki], L_.law_.step(i).b.margin(e[ki]));
      char buf[160];
      std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) between grid points", i, i, e[ki]);
      L_.fail(RunStatus::non_finite, buf, tr, y);
      return Next::stop;
    }
  // An event: with the trajectory recorded, the condition just before it (u held) and at it
  // (RunResultN::brackets); then u = varpi.
  EventBracket br{tr, std::numeric_limits<double>::quiet_NaN(), 0.0};
  const double tb = tr - kEventBracket_s;
  LoopN::State yb{};
  double dh = 0.0;
  if (L_.record_ && tb >= t_restart_ && cvode_ok(S_.dense(tb, yb.data())) && L_.sys_.dhat(tb, yb.data(), dh))
    br.before = L_.sys_.see(tb, yb.data(), dh).D.cond;
  const auto D = L_.observe(tr, y, LoopN::At::event);
  if (!D) return Next::stop;
  br.at = D->cond;
  if (L_.record_) L_.out_.brackets.push_back(br);
  if (!L_.fire(tr, D->varpi, y)) return Next::stop;
  if (L_.record_) L_.out_.trajectory.u.push_back(L_.sys_.u());
  t_restart_ = tr;
  return Next::restart;
}

void LoopN::run_adaptive(SUNContext ctx) {
  const bool event = s_.sim.monitor == Monitor::continuous && s_.trigger.mode != TriggerMode::ttm;
  PlantSolverSettings ps = plant_solver_settings(s_, plant_solver_kind(s_, s_.observer.form == ObserverForm::literal));
  ps.n = sys_.ny();
  ps.root_directions.assign(static_cast<std::size_t>(truth_.n), -1);
  if (event) ps.root_directions.push_back(+1);
  ps.switches = sys_.nswitches();
  // t = 0: the grid point and the first update.
  State y = x_;
  const auto D0 = observe(0.0, y.data(), At::sample);
  if (!D0 || !fire(0.0, D0->varpi, y.data())) return;
  if (record_) out_.trajectory.u.push_back(sys_.u());
  std::unique_ptr<PlantSolver> solver = parts_.solver ? parts_.solver(ps, sys_, ctx) : make_plant_solver(ps, sys_, ctx);
  PlantSolver& S = *solver;
  if (solver_ok(S.init(0.0, y.data()), "solver init", 0.0, y.data(), S)) {
    // The metrics at the output grid, the sampling instants and the events.
    OutputSchedule sched(s_.sim.output_dt, s_.sim.Ts, s_.sim.t_end, !event);
    DrivenN loop(*this, S);
    long restarts = 0;
    drive(S, ps.n, static_cast<int>(ps.root_directions.size()), sched, loop, restarts);
  }
  steps_ += S.steps();
  out_.summary.interior_roots = S.interior_roots();
}

}  // namespace ftaudit::sim::detail
