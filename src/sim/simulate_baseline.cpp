#include "src/sim/simulate_baseline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "src/control/trigger.hpp"
#include "src/core/error.hpp"
#include "src/core/stats.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/baseline_record.hpp"
#include "src/sim/sample_grid.hpp"
#include "src/solvers/fixed_step.hpp"

namespace ftaudit::sim {

BaselineController make_baseline_controller(const Scenario& s) {
  BaselineController c;
  c.design = s.control.design;
  const Plant model = model_plant(s);
  if (c.design == Design::fts) c.law = make_fts_law(model, s.reference, s.barrier, s.control);
  if (c.design == Design::fteso) {
    ControlParams cp = s.control;
    cp.design = Design::fixed_time;
    c.law = VirtualLaw::from(model, s.reference, s.barrier, cp);
    c.eso = FixedTimeEso::from(s.baseline);
  }
  if (c.design == Design::rbfnn) c.nn = RbfnnLaw::from(model, s.reference, s.barrier, s.control, s.baseline);
  return c;
}

namespace {

using State = std::vector<double>;  // x1, x2, xi...

/// Fixed-step monitoring: one RK4 or Euler step of sim.Ts between the sampling instants.
class FixedStepBaseline {
 public:
  FixedStepBaseline(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record)
      : s_(s),
        c_(c),
        out_(out),
        record_(record),
        rec_(s, c, out, record),
        y_(2 + c.states(), 0.0),
        stepper_(s.sim.integrator, y_.size()) {}
  void run();

 private:
  void rhs(const double* y, double* dy, double t) const {
    std::fill(dy, dy + y_.size(), 0.0);
    const Plant& truth = rec_.truth();
    const double x1 = y[0], x2 = y[1];
    dy[0] = truth.f1(x1) + truth.g1(x1) * x2;
    dy[1] = truth.f2(x1, x2) + truth.g2(x1, x2) * u_ + truth.d(t);
    if (y_.size() > 2) c_.eval(t, x1, x2, y + 2, u_, dy + 2);
  }
  bool sample(double t, bool last);
  bool advance(double t0, double t1);
  void finish();

  const Scenario& s_;
  const BaselineController& c_;
  BaselineResult& out_;
  bool record_;
  detail::BaselineRecord rec_;  // the true plant, the trigger, the update log and the records
  State y_;
  FixedStepper stepper_;
  double u_ = 0.0;
  bool first_ = true;  // no sample taken yet: the update at t = 0
  struct Counters {
    long steps = 0, rhs_evals = 0;
  } count_;
};

bool FixedStepBaseline::sample(double t, bool last) {
  const auto E = rec_.check(t, y_.data(), u_, "a sampling instant");
  if (!E) return false;
  double varpi = E->ubar, cond = 0.0;
  if (!c_.time_triggered()) {
    const Trigger::Decision D = rec_.trigger().decide(E->e2, E->e2_dot, E->ubar, u_);
    varpi = D.varpi, cond = D.cond;
  }
  if (!rec_.record(t, y_.data(), *E, varpi)) return false;
  const bool fire = !last && (first_ || c_.time_triggered() || s_.trigger.mode == TriggerMode::ttm || cond >= 0.0);
  first_ = false;
  if (fire) {
    u_ = varpi;
    if (!rec_.update(t, u_, y_.data())) return false;
  }
  if (record_) out_.run.trajectory.u.push_back(u_);
  return true;
}

bool FixedStepBaseline::advance(double t0, double t1) {
  auto f = [this](double t, const double* y, double* dy) { rhs(y, dy, t); };
  count_.rhs_evals += stepper_.step(f, t0, t1 - t0, y_.data());
  ++count_.steps;
  return true;
}

void FixedStepBaseline::run() {
  y_[0] = s_.init.x1;
  y_[1] = s_.init.x2;
  c_.init(s_.init.x1, s_.init.x2, s_.init.dhat, y_.data() + 2);
  for_each_sample(
      s_.sim.Ts, s_.sim.t_end, [this](double t, bool last) { return sample(t, last); },
      [this](double t0, double t1) { return advance(t0, t1); });
  finish();
}

void FixedStepBaseline::finish() {
  rec_.finish("fixed-step", count_.steps, count_.rhs_evals);
}

}  // namespace

BaselineResult simulate_baseline(const Scenario& s, bool record, const BaselineController* controller) {
  validate(s);
  if (!is_baseline(s.control.design))
    throw InvalidParameter("control.design", s.control.design == Design::fixed_time ? "fixed-time" : "finite-time",
                           "rbfnn | fts | fteso (the proposed designs: simulate)");
  const auto t0 = std::chrono::steady_clock::now();
  BaselineResult r;
  const BaselineController c = controller ? *controller : make_baseline_controller(s);
  if (s.sim.monitor == Monitor::fixed_step)
    FixedStepBaseline(s, c, r, record).run();
  else
    detail::simulate_baseline_adaptive(s, c, r, record);
  r.run.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ftaudit::sim
