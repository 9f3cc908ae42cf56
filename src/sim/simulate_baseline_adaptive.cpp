// Continuous and sampled monitoring of a comparison baseline (sim.monitor = continuous |
// sampled; docs/baselines.md), on the event loop of every adaptively integrated run
// (src/sim/event_driver.hpp), as the proposed loop's: one plant solver
// (src/solvers/plant_solver.hpp) integrates the plant and the controller's states xi under the
// held u, with the barrier margins as root functions (direction down).
// - Continuous, fteso under an event trigger (trigger.mode = aetm | fixed): the event condition
//   of eqs. 47-49 (Trigger::decide, the proposed loop's; direction up) and, under the AETM, the
//   switching functions of its thresholds (Trigger::switches) are root functions too. A root of
//   the condition is an event: u = varpi there, and the solver restarts.
// - Sampled, and time-triggered (trigger.mode = ttm, the only mode of rbfnn and fts): at every
//   sampling instant k Ts, u = u_bar (fteso: varpi) under ttm; fteso under an event trigger
//   updates there when the condition holds. An update restarts the solver.
// The metrics are taken at every query instant (the output grid sim.output_dt and the sampling
// instants) from the solver's interpolant, the trajectory at the output grid (as the proposed
// loop's, src/sim/adaptive_driver.cpp).
// Solver: sim.solver = dopri5 (Boost.Odeint, roots by TOMS 748 on its interpolant; at most 5
// states: fts, fteso), cvode (any number of states: sim.lmm = auto | adams is CVODE Adams with
// fixed-point iteration, bdf is CVODE BDF with Newton on the forward-difference Jacobian) or
// erk (ARKODE Dormand-Prince): the proposed loop's choice (plant_solver_kind).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "src/control/trigger.hpp"
#include "src/core/stats.hpp"
#include "src/sim/baseline_record.hpp"
#include "src/sim/event_driver.hpp"
#include "src/sim/output_schedule.hpp"
#include "src/sim/simulate_baseline.hpp"
#include "src/sim/track_setup.hpp"
#include "src/solvers/plant_solver.hpp"
#include "src/solvers/sundials_codes.hpp"
#include "src/solvers/sundials_context.hpp"

namespace ftaudit::sim::detail {
namespace {

/// The baseline's closed loop as the plant solver sees it: y = (x1, x2, xi...), u held.
class BaselineSystem final : public OdeSystem {
 public:
  BaselineSystem(const Plant& truth, const BaselineController& c, const Trigger& trig, std::size_t nroots,
                 bool switches)
      : truth_(truth), c_(c), trig_(trig), nroots_(nroots), switches_(switches), n_(2 + c.states()) {}
  void rhs(double t, const double* y, double* yd) override {
    ++rhs_evals;
    const double x1 = y[0], x2 = y[1];
    yd[0] = truth_.f1(x1) + truth_.g1(x1) * x2;
    yd[1] = truth_.f2(x1, x2) + truth_.g2(x1, x2) * u + truth_.d(t);
    if (n_ > 2) c_.eval(t, x1, x2, y + 2, u, yd + 2);
  }
  bool roots(double t, const double* y, double* g) override {
    ++root_evals;
    const BaselineController::Eval E = c_.eval(t, y[0], y[1], y + 2, u, nullptr);
    g[0] = E.margin1;
    g[1] = E.margin2;
    if (nroots_ == 3) {
      const double cond = trig_.decide(E.e2, E.e2_dot, E.ubar, u).cond;
      g[2] = std::isnan(cond) ? 1.0 : cond;  // a non-finite condition fires (the proposed loop's rule)
    }
    if (switches_) {
      const auto w = trig_.switches(E.e2, E.e2_dot);
      std::copy(w.begin(), w.end(), g + nroots_);
    }
    return true;
  }
  /// Forward differences (CVODE BDF's Newton iteration; Adams with fixed-point iteration and the
  /// explicit Runge-Kutta pairs do not call it).
  void jacobian(double t, const double* y, double* J) override {
    std::vector<double> yp(y, y + n_), f0(n_), f1(n_);
    rhs(t, y, f0.data());
    for (std::size_t j = 0; j < n_; ++j) {
      const double h = 1e-7 * std::max(1.0, std::fabs(y[j]));
      yp[j] = y[j] + h;
      rhs(t, yp.data(), f1.data());
      yp[j] = y[j];
      for (std::size_t i = 0; i < n_; ++i) J[j * n_ + i] = (f1[i] - f0[i]) / h;
    }
  }
  double u = 0.0;
  long rhs_evals = 0, root_evals = 0;

 private:
  const Plant& truth_;
  const BaselineController& c_;
  const Trigger& trig_;
  std::size_t nroots_;
  bool switches_;
  std::size_t n_;
};

class AdaptiveBaseline final : public DrivenLoop {
 public:
  AdaptiveBaseline(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record)
      : s_(s),
        c_(c),
        out_(out),
        record_(record),
        rec_(s, c, out, record),
        event_(s.sim.monitor == Monitor::continuous && !c.time_triggered() && s.trigger.mode != TriggerMode::ttm),
        every_sample_(c.time_triggered() || s.trigger.mode == TriggerMode::ttm),
        sys_(rec_.truth(), c_, rec_.trigger(), event_ ? 3 : 2, event_ && s.trigger.mode == TriggerMode::aetm) {}
  void run();

  bool step_ok(double, const double*) override { return true; }
  Next at_query(const Query& q, const double* y) override;
  Next at_root(double tr, const double* y, const int* found) override;
  void solver_failed(int flag, const char* what, double t, const double* y) override;

 private:
  /// What the controller gives at (t, y) under the held u: varpi (u_bar for rbfnn and fts,
  /// eq. 47 for fteso) and, for fteso, eq. 47's condition.
  struct Seen {
    double varpi, cond;
  };
  Seen see(double t, const double* y) const {
    const BaselineController::Eval E = c_.eval(t, y[0], y[1], y + 2, sys_.u, nullptr);
    if (c_.time_triggered()) return {E.ubar, 0.0};
    const Trigger::Decision D = rec_.trigger().decide(E.e2, E.e2_dot, E.ubar, sys_.u);
    return {D.varpi, D.cond};
  }
  bool observe(double t, const double* y, double varpi, bool output);
  bool fire(double t, const double* y, double varpi);
  void fail(RunStatus st, const std::string& msg, double t, const double* y) { rec_.fail(st, msg, t, y); }
  void finish(const std::string& solver, long steps);

  const Scenario& s_;
  const BaselineController& c_;
  BaselineResult& out_;
  bool record_;
  BaselineRecord rec_;  // the true plant, the trigger, the update log and the records
  bool event_;          // continuous, fteso under an event trigger: events are roots of the condition
  bool every_sample_;   // time-triggered: an update at every sampling instant
  BaselineSystem sys_;  // reads rec_'s plant and trigger
  std::unique_ptr<PlantSolver> solver_;
  long restarts_ = 0;
};

void AdaptiveBaseline::solver_failed(int flag, const char* what, double t, const double* y) {
  fail(RunStatus::solver_failure, failure_text(*solver_, flag, what), t, y);
  out_.run.summary.cvode_code = flag;
  out_.run.summary.cvode_code_name = solver_->code_name(flag);
}

/// The query instant t (varpi there under the held u): the metrics, the trace and (record, at a
/// point of the output grid) the trajectory but u, which the caller pushes after any update at t.
bool AdaptiveBaseline::observe(double t, const double* y, double varpi, bool output) {
  const auto E = rec_.check(t, y, sys_.u, s_.sim.monitor == Monitor::sampled ? "a sampling instant" : "a grid point");
  return E && rec_.record(t, y, *E, varpi, output);
}

/// A control update at t: u = v, varpi there (counted, guarded against Zeno behaviour).
bool AdaptiveBaseline::fire(double t, const double* y, double v) {
  if (!std::isfinite(v)) {
    fail(RunStatus::non_finite, "non-finite control at an update", t, y);
    return false;
  }
  sys_.u = v;
  return rec_.update(t, v, y);
}

DrivenLoop::Next AdaptiveBaseline::at_query(const Query& q, const double* y) {
  const Seen v = see(q.t, y);
  if (!observe(q.t, y, v.varpi, q.output)) return Next::stop;
  // At a sampling instant: time-triggered, an update at every k Ts; sampled fteso under an
  // event trigger, where the condition of eq. 47 holds.
  const bool update = q.sample && !q.last && (every_sample_ || v.cond >= 0.0);
  if (update && !fire(q.t, y, v.varpi)) return Next::stop;
  if (record_ && q.output) out_.run.trajectory.u.push_back(sys_.u);
  return update ? Next::restart : Next::go;
}

DrivenLoop::Next AdaptiveBaseline::at_root(double tr, const double* y, const int* found) {
  if (found[0] || found[1]) {
    out_.run.summary.constraints_ok = false;
    const BaselineController::Eval E = c_.eval(tr, y[0], y[1], y + 2, sys_.u, nullptr);
    char buf[160];
    std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) between grid points", found[0] ? 1 : 2,
                  found[0] ? 1 : 2, found[0] ? E.e1 : E.e2);
    fail(RunStatus::non_finite, buf, tr, y);
    return Next::stop;
  }
  return fire(tr, y, see(tr, y).varpi) ? Next::restart : Next::stop;
}

void AdaptiveBaseline::run() {
  const std::size_t n = 2 + c_.states();
  std::vector<double> y(n, 0.0);
  y[0] = s_.init.x1;
  y[1] = s_.init.x2;
  c_.init(s_.init.x1, s_.init.x2, s_.init.dhat, y.data() + 2);
  // No FTDO in y (fts, rbfnn estimate no disturbance; fteso's ESO is not the stiff
  // implementable FTDO): sim.lmm = auto is Adams, as for the plant alone.
  PlantSolverSettings ps = plant_solver_settings(s_, plant_solver_kind(s_, /*observer_on_its_own=*/true));
  ps.n = static_cast<int>(n);
  ps.root_directions = {-1, -1};
  if (event_) ps.root_directions.push_back(+1);
  ps.switches = event_ && s_.trigger.mode == TriggerMode::aetm ? Trigger::kSwitches : 0;
  SundialsContext ctx;
  auto done = [&] { finish(to_string(ps.kind), solver_ ? solver_->steps() : 0); };
  if (!ctx.ok()) {
    fail(RunStatus::solver_failure, "SUNContext_Create failed", 0.0, y.data());
    return done();
  }
  // t = 0: the first update, then the grid point (u after the update, as the sampled loop).
  if (!fire(0.0, y.data(), see(0.0, y.data()).varpi) || !observe(0.0, y.data(), see(0.0, y.data()).varpi, true))
    return done();
  if (record_) out_.run.trajectory.u.push_back(sys_.u);
  solver_ = make_plant_solver(ps, sys_, ctx.get());
  if (const int flag = solver_->init(0.0, y.data()); !cvode_ok(flag)) {
    solver_failed(flag, "solver init", 0.0, y.data());
    return done();
  }
  // The metrics at the output grid (sim.output_dt) and at the sampling instants k Ts (sampled
  // monitoring, or time-triggered updates).
  OutputSchedule sched(s_.sim.output_dt, s_.sim.Ts, s_.sim.t_end, !event_);
  drive(*solver_, ps.n, static_cast<int>(ps.root_directions.size()), sched, *this, restarts_);
  done();
}

void AdaptiveBaseline::finish(const std::string& solver, long steps) {
  rec_.finish(solver, steps, sys_.rhs_evals);
  out_.run.summary.root_evals = sys_.root_evals;
  out_.run.summary.restarts = restarts_;
  out_.run.summary.interior_roots = solver_ ? solver_->interior_roots() : 0;
}

}  // namespace

void simulate_baseline_adaptive(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record) {
  AdaptiveBaseline(s, c, out, record).run();
}

}  // namespace ftaudit::sim::detail
