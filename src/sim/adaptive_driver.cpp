// The n = 2 loop under an adaptive integrator (run_adaptive, src/sim/control_loop.hpp), on the
// event loop of src/sim/event_driver.hpp. At a sampling instant the trigger is checked (and
// ttm updates); under continuous monitoring an update is a root of the event condition. A
// root of a barrier margin stops the run: the state reached the barrier. Output-grid points
// that are not sampling instants only feed the metrics and the trajectory.
#include <array>
#include <cstdio>
#include <memory>

#include "src/sim/control_loop.hpp"
#include "src/sim/event_driver.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {
namespace {

class AdaptiveLoop final : public DrivenLoop {
 public:
  AdaptiveLoop(ControlLoop& loop, bool record) : loop_(loop), sys_(loop.system()), record_(record) {}
  bool run(PlantSolverSettings ps, SUNContext ctx, DriverStats& stats);
  long solver_steps() const { return solver_ ? solver_->steps() : 0; }
  long interior_roots() const { return solver_ ? solver_->interior_roots() : 0; }

  bool step_ok(double, const double*) override { return !loop_.failure().failed() && !loop_.sink().failed(); }
  Next at_query(const Query& q, const double* y) override;
  Next at_root(double tr, const double* y, const int* found) override;
  void solver_failed(int flag, const char* what, double t, const double* y) override;

 private:
  ControlLoop& loop_;
  ClosedLoopSystem& sys_;
  bool record_;
  std::unique_ptr<PlantSolver> solver_;
  Point p_{};
};

void AdaptiveLoop::solver_failed(int flag, const char* what, double t, const double* y) {
  loop_.failure().fail(RunStatus::solver_failure, failure_text(*solver_, flag, what), t,
                       sys_.failure_state(t, y).data(), sys_.full_n(), flag, solver_->code_name(flag));
}

bool AdaptiveLoop::run(PlantSolverSettings ps, SUNContext ctx, DriverStats& stats) {
  const Scenario& s = loop_.scenario();
  const bool continuous = s.sim.monitor == Monitor::continuous && s.trigger.mode != TriggerMode::ttm;
  const int nroots = continuous ? 3 : 2;
  // The event condition jumps where the adaptive thresholds switch (dopri5 locates such a
  // jump as the zero of the switch behind it).
  const bool switches = nroots == 3 && s.trigger.mode == TriggerMode::aetm;
  sys_.set_roots(nroots, switches);
  std::array<double, 4> y0{};
  y0[0] = s.init.x1;
  y0[1] = s.init.x2;
  y0[2] = s.init.dhat;
  if (sys_.full_n() == 4) y0[3] = s.init.x2;  // the copy starts at the measured x2
  if (sys_.split() && !sys_.ensure_observer(0.0, y0.data())) return false;
  p_ = sys_.point(0.0, y0.data());
  if (!loop_.fire(0.0, y0.data(), p_)) {
    loop_.observe(p_, y0.data(), false);
    return false;
  }
  ps.n = sys_.ny();
  ps.root_directions.assign({-1, -1, +1});
  ps.root_directions.resize(static_cast<std::size_t>(nroots));
  ps.switches = switches ? Trigger::kSwitches : 0;
  solver_ = make_plant_solver(ps, sys_, ctx);
  stats.plant_solver = to_string(ps.kind);
  if (const int flag = solver_->init(0.0, y0.data()); !cvode_ok(flag)) {
    solver_failed(flag, "solver init", 0.0, y0.data());
    return false;
  }
  OutputSchedule sched(s.sim.output_dt, s.sim.Ts, s.sim.t_end, !continuous);
  loop_.observe(p_, y0.data(), record_);  // the t = 0 grid point
  return drive(*solver_, ps.n, nroots, sched, *this, stats.restarts);
}

DrivenLoop::Next AdaptiveLoop::at_query(const Query& q, const double* yq) {
  if (!sys_.ensure_observer(q.t, yq)) return Next::stop;
  if (!q.sample) {  // the output grid (or t_end off it): its Point does not act on the loop
    return loop_.observe_grid(q.t, yq, q.output && record_) ? Next::go : Next::stop;
  }
  std::array<double, 4> yf = sys_.full(q.t, yq);
  p_ = sys_.point(q.t, yf.data());
  if (!loop_.check(q.t, yf.data(), p_)) return Next::stop;
  if (q.output) loop_.observe(p_, yf.data(), record_);
  if (q.last || (loop_.scenario().trigger.mode != TriggerMode::ttm && !(p_.cond >= 0.0))) return Next::go;
  if (!q.output) loop_.observe(p_, yf.data(), false);
  return loop_.fire(q.t, yf.data(), p_) ? Next::restart : Next::stop;
}

DrivenLoop::Next AdaptiveLoop::at_root(double tr, const double* ys, const int* found) {
  if (!sys_.ensure_observer(tr, ys)) return Next::stop;
  std::array<double, 4> yf = sys_.full(tr, ys);
  p_ = sys_.point(tr, yf.data());
  loop_.observe(p_, yf.data(), false);
  if (found[0] || found[1]) {
    loop_.failure().barrier_hit();
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s reached the barrier (%s)", found[0] ? "e1" : "e2", errors_text(p_).c_str());
    loop_.failure().fail(RunStatus::non_finite, buf, tr, yf.data(), sys_.full_n());
    return Next::stop;
  }
  return loop_.fire(tr, yf.data(), p_) ? Next::restart : Next::stop;
}

}  // namespace

bool run_adaptive(ControlLoop& loop, PlantSolverSettings settings, SUNContext ctx, bool record_trajectory,
                  DriverStats& stats) {
  AdaptiveLoop d(loop, record_trajectory);
  const bool ok = d.run(std::move(settings), ctx, stats);
  stats.steps += d.solver_steps();
  stats.interior_roots += d.interior_roots();
  return ok;
}

}  // namespace ftaudit::sim
