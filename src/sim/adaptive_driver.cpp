// The adaptive driver: one internal step of the plant integrator at a time; every query
// instant inside the step (output grid, sampling instants, t_end; OutputSchedule) is answered
// from the integrator's interpolant, in time order, before a root found in the step is acted
// on. A control update (at a sampling instant, or at a root of the event condition under
// continuous monitoring) restarts the integrator there and discards the rest of the step.
// A root of a barrier margin stops the run: the state reached the barrier.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include <cvode/cvode.h>

#include "src/sim/control_loop.hpp"
#include "src/sim/output_schedule.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {
namespace {

class AdaptiveDriver {
 public:
  AdaptiveDriver(ControlLoop& loop, bool record) : loop_(loop), sys_(loop.system()), record_(record) {}
  bool run(PlantSolverSettings ps, SUNContext ctx, DriverStats& stats);
  long solver_steps() const { return solver_ ? solver_->steps() : 0; }

 private:
  /// true when flag is a success; otherwise the run failed, named by the solver.
  bool ok(int flag, const char* what, double t, const double* y);
  /// Acts on the query instants in the step to tr; false: stop; restarted: a control update.
  bool answer_queries(double tr, const double* ys, bool& restarted, DriverStats& stats);
  bool act_on_root(double tr, double* ys, DriverStats& stats);

  ControlLoop& loop_;
  ClosedLoopSystem& sys_;
  bool record_;
  std::unique_ptr<PlantSolver> solver_;
  std::unique_ptr<OutputSchedule> sched_;
  Point p_{};
};

bool AdaptiveDriver::ok(int flag, const char* what, double t, const double* y) {
  if (cvode_ok(flag)) return true;
  const std::string name = solver_->code_name(flag);
  const std::string& m = solver_->message();
  loop_.failure().fail(RunStatus::solver_failure,
                       std::string(what) + " returned " + name + (m.empty() ? "" : " (" + m + ")"), t,
                       sys_.failure_state(t, y).data(), sys_.full_n(), flag, name);
  return false;
}

bool AdaptiveDriver::run(PlantSolverSettings ps, SUNContext ctx, DriverStats& stats) {
  const Scenario& s = loop_.scenario();
  const bool continuous = s.sim.monitor == Monitor::continuous && s.trigger.mode != TriggerMode::ttm;
  const int nroots = continuous ? 3 : 2;
  // The event condition jumps where the adaptive thresholds switch (dopri5 locates such a
  // jump as the zero of the switch behind it).
  const bool switches = nroots == 3 && s.trigger.mode == TriggerMode::aetm;
  sys_.set_roots(nroots, switches);
  const double t_end = s.sim.t_end;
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
  if (!ok(solver_->init(0.0, y0.data()), "solver init", 0.0, y0.data())) return false;
  sched_ = std::make_unique<OutputSchedule>(s.sim.output_dt, s.sim.Ts, t_end, !continuous);
  loop_.observe(p_, y0.data(), record_);  // the t = 0 grid point
  double tr = 0.0;
  for (;;) {
    const int flag = solver_->step(t_end, tr);
    if (loop_.failure().failed()) return false;  // the observer track failed inside a callback
    if (loop_.sink().failed()) return false;     // the attempt is discarded (GridWorker)
    double* ys = solver_->y();
    if (!ok(flag, "step", tr, ys)) return false;
    const bool root = flag == CV_ROOT_RETURN;  // == ARK_ROOT_RETURN
    bool restarted = false;
    if (!answer_queries(tr, ys, restarted, stats)) return false;
    if (restarted) continue;
    if (sched_->finished()) return true;
    if (!root || tr > t_end) continue;
    if (!act_on_root(tr, ys, stats)) return false;
  }
}

bool AdaptiveDriver::answer_queries(double tr, const double* ys, bool& restarted, DriverStats& stats) {
  const Scenario& s = loop_.scenario();
  OutputSchedule& sc = *sched_;
  std::array<double, 4> yq{};
  for (;;) {
    const double tq = sc.next();
    if (tq == HUGE_VAL || tq > tr) return true;
    const bool at_out = sc.is_output(tq);
    const bool at_samp = sc.is_sample(tq);
    sc.reach(tq);
    if (!ok(solver_->dense(tq, yq.data()), "dense output", tr, ys)) return false;
    if (!sys_.ensure_observer(tq, yq.data())) return false;
    if (!at_samp) {  // the output grid (or t_end off it): its Point does not act on the loop
      if (!loop_.observe_grid(tq, yq.data(), at_out && record_)) return false;
      if (at_out) sc.output_done();
      continue;
    }
    std::array<double, 4> yf = sys_.full(tq, yq.data());
    p_ = sys_.point(tq, yf.data());
    if (!loop_.check(tq, yf.data(), p_)) return false;
    if (at_out) {
      loop_.observe(p_, yf.data(), record_);
      sc.output_done();
    }
    sc.sample_done();
    if (tq < sc.t_end() && (s.trigger.mode == TriggerMode::ttm || p_.cond >= 0.0)) {
      if (!at_out) loop_.observe(p_, yf.data(), false);
      if (!loop_.fire(tq, yf.data(), p_)) return false;
      ++stats.restarts;
      if (!ok(solver_->restart(tq, yq.data()), "restart", tq, yq.data())) return false;
      restarted = true;
      return true;
    }
  }
}

bool AdaptiveDriver::act_on_root(double tr, double* ys, DriverStats& stats) {
  int found[3] = {0, 0, 0};
  if (!sys_.ensure_observer(tr, ys)) return false;
  std::array<double, 4> yf = sys_.full(tr, ys);
  if (!ok(solver_->root_info(found), "root_info", tr, ys)) return false;
  p_ = sys_.point(tr, yf.data());
  if (found[0] || found[1]) {
    loop_.observe(p_, yf.data(), false);
    loop_.failure().barrier_hit();
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s reached the barrier (%s)", found[0] ? "e1" : "e2", errors_text(p_).c_str());
    loop_.failure().fail(RunStatus::non_finite, buf, tr, yf.data(), sys_.full_n());
    return false;
  }
  loop_.observe(p_, yf.data(), false);
  if (!loop_.fire(tr, yf.data(), p_)) return false;
  ++stats.restarts;
  return ok(solver_->restart(tr, ys), "restart", tr, ys);
}

}  // namespace

bool run_adaptive(ControlLoop& loop, PlantSolverSettings settings, SUNContext ctx, bool record_trajectory,
                  DriverStats& stats) {
  AdaptiveDriver d(loop, record_trajectory);
  const bool ok = d.run(std::move(settings), ctx, stats);
  stats.steps += d.solver_steps();
  return ok;
}

}  // namespace ftaudit::sim
