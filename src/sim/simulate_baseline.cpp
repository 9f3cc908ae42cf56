#include "src/sim/simulate_baseline.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <boost/numeric/odeint.hpp>

#include "src/control/trigger.hpp"
#include "src/core/error.hpp"
#include "src/core/stats.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/control_updates.hpp"
#include "src/sim/sample_grid.hpp"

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

/// Thrown by the step observer: the state left a barrier or the step budget ran out.
struct StopIntegration {
  double t;
  State y;
  std::string why;
};

class BaselineLoop {
 public:
  BaselineLoop(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record)
      : s_(s),
        c_(c),
        out_(out),
        record_(record),
        truth_(true_plant(s)),
        trig_{s.trigger, s.control.r},
        updates_(s.sim, record ? &out.run.events : nullptr) {}
  void run();

 private:
  void rhs(const State& y, State& dy, double t) const {
    dy.assign(y.size(), 0.0);
    const double x1 = y[0], x2 = y[1];
    dy[0] = truth_.f1(x1) + truth_.g1(x1) * x2;
    dy[1] = truth_.f2(x1, x2) + truth_.g2(x1, x2) * u_ + truth_.d(t);
    if (y.size() > 2) c_.eval(t, x1, x2, y.data() + 2, u_, dy.data() + 2);
  }
  bool sample(double t, bool last);
  bool advance(double t0, double t1);
  void fail(RunStatus st, const std::string& msg, double t, const State& y);
  void finish();

  const Scenario& s_;
  const BaselineController& c_;
  BaselineResult& out_;
  bool record_;
  Plant truth_;
  Trigger trig_;
  ControlUpdates updates_;
  State y_;
  double u_ = 0.0;
  struct Samples {  // at the sampling instants
    std::vector<double> t, abs_e1, abs_dtilde;
    double max_xd = 0.0, max_d = 0.0;
  } pts_;
  struct Counters {
    long steps = 0, rhs_evals = 0;
  } count_;
  bool failed_ = false;
};

void BaselineLoop::fail(RunStatus st, const std::string& msg, double t, const State& y) {
  if (failed_) return;
  failed_ = true;
  Summary& S = out_.run.summary;
  S.status = st;
  S.message = msg;
  S.fail_t = t;
  S.fail_state.assign(y.begin(), y.begin() + 2);
}

bool BaselineLoop::sample(double t, bool last) {
  Summary& S = out_.run.summary;
  for (double v : y_)
    if (!std::isfinite(v)) {
      fail(RunStatus::non_finite, "non-finite state", t, y_);
      return false;
    }
  const double x1 = y_[0], x2 = y_[1], d = truth_.d(t);
  const BaselineController::Eval E = c_.eval(t, x1, x2, y_.data() + 2, u_, nullptr);
  const bool first = pts_.t.empty();
  for (int i = 0; i < 2; ++i) {
    const double m = i == 0 ? E.margin1 : E.margin2, e = i == 0 ? E.e1 : E.e2;
    double& margin = i == 0 ? S.margin_e1 : S.margin_e2;
    if (first || m < margin) margin = m, (i == 0 ? S.t_margin_e1 : S.t_margin_e2) = t;
    (i == 0 ? S.max_abs_e1 : S.max_abs_e2) = std::max(i == 0 ? S.max_abs_e1 : S.max_abs_e2, std::fabs(e));
    if (!(m > 0.0)) {
      S.constraints_ok = false;
      char buf[160];
      std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) at a sampling instant", i + 1, i + 1, e);
      fail(RunStatus::non_finite, buf, t, y_);
      return false;
    }
  }
  double varpi = E.ubar, cond = 0.0;
  if (!c_.time_triggered()) {
    const Trigger::Decision D = trig_.decide(E.e2, E.e2_dot, E.ubar, u_);
    varpi = D.varpi, cond = D.cond;
  }
  if (!std::isfinite(varpi) || !std::isfinite(E.ubar)) {
    fail(RunStatus::non_finite, "non-finite control (u_bar = " + std::to_string(E.ubar) + ")", t, y_);
    return false;
  }
  S.max_abs_varpi = std::max(S.max_abs_varpi, std::fabs(varpi));
  pts_.t.push_back(t);
  pts_.abs_e1.push_back(std::fabs(E.e1));
  pts_.abs_dtilde.push_back(std::fabs(d - E.dhat));
  pts_.max_xd = std::max(pts_.max_xd, std::fabs(E.xd));
  pts_.max_d = std::max(pts_.max_d, std::fabs(d));
  BaselineTrace& tr = out_.trace;
  tr.t.push_back(t);
  tr.V.push_back(E.V);
  if (c_.design == Design::rbfnn) {
    const std::size_t n1 = c_.nn.net1.size(), n2 = c_.nn.net2.size();
    double w1 = 0.0, w2 = 0.0;
    for (std::size_t j = 0; j < n1; ++j) w1 += y_[3 + j] * y_[3 + j];
    for (std::size_t j = 0; j < n2; ++j) w2 += y_[3 + n1 + j] * y_[3 + n1 + j];
    tr.norm_W1.push_back(std::sqrt(w1));
    tr.norm_W2.push_back(std::sqrt(w2));
    tr.bound_W1.push_back(E.norm_S1 * std::fabs(E.s1) / s_.baseline.nn_sigma);
    tr.bound_W2.push_back(E.norm_S2 * std::fabs(E.s2) / s_.baseline.nn_sigma);
  }
  if (record_) {
    Trajectory& T = out_.run.trajectory;
    T.t.push_back(t), T.x1.push_back(x1), T.x2.push_back(x2), T.xd.push_back(E.xd);
    T.e1.push_back(E.e1), T.e2.push_back(E.e2), T.d.push_back(d), T.dhat.push_back(E.dhat);
    T.varpi.push_back(varpi), T.V.push_back(E.V);
  }
  const bool fire = !last && (first || c_.time_triggered() || s_.trigger.mode == TriggerMode::ttm || cond >= 0.0);
  if (fire) {
    u_ = varpi;
    if (const auto stop = updates_.add(t, u_)) {
      fail(RunStatus::zeno_guard, *stop, t, y_);
      return false;
    }
  }
  if (record_) out_.run.trajectory.u.push_back(u_);
  return true;
}

bool BaselineLoop::advance(double t0, double t1) {
  namespace odeint = boost::numeric::odeint;
  auto f = [this](const State& y, State& dy, double t) {
    ++count_.rhs_evals;
    rhs(y, dy, t);
  };
  if (s_.sim.monitor == Monitor::fixed_step) {
    if (s_.sim.integrator == FixedStepMethod::rk4) {
      odeint::runge_kutta4<State> rk4;
      rk4.do_step(f, y_, t0, t1 - t0);
    } else {
      odeint::euler<State> eu;
      eu.do_step(f, y_, t0, t1 - t0);
    }
    ++count_.steps;
    return true;
  }
  auto stepper = odeint::make_controlled(s_.sim.atol, s_.sim.rtol, odeint::runge_kutta_dopri5<State>());
  auto check = [&](const State& y, double t) {
    if (t == t0) return;
    if (++count_.steps > s_.sim.max_steps) throw StopIntegration{t, y, "step budget sim.max_steps exhausted"};
    const BaselineController::Eval E = c_.eval(t, y[0], y[1], y.data() + 2, u_, nullptr);
    if (!(E.margin1 > 0.0) || !(E.margin2 > 0.0)) {
      const int i = E.margin1 > 0.0 ? 2 : 1;
      char buf[160];
      std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) between samples", i, i,
                    i == 1 ? E.e1 : E.e2);
      throw StopIntegration{t, y, buf};
    }
  };
  try {
    odeint::integrate_adaptive(stepper, f, y_, t0, t1, (t1 - t0) / 4.0, check);
  } catch (const StopIntegration& stop) {
    const bool barrier = stop.why.find("barrier") != std::string::npos;
    if (barrier) out_.run.summary.constraints_ok = false;
    fail(barrier ? RunStatus::non_finite : RunStatus::solver_failure, stop.why, stop.t, stop.y);
    return false;
  }
  return true;
}

void BaselineLoop::run() {
  y_.assign(2 + c_.states(), 0.0);
  y_[0] = s_.init.x1;
  y_[1] = s_.init.x2;
  c_.init(s_.init.x1, s_.init.x2, s_.init.dhat, y_.data() + 2);
  for_each_sample(
      s_.sim.Ts, s_.sim.t_end, [this](double t, bool last) { return sample(t, last); },
      [this](double t0, double t1) { return advance(t0, t1); });
  finish();
}

void BaselineLoop::finish() {
  Summary& S = out_.run.summary;
  updates_.write_to(S);
  S.t_final = pts_.t.empty() ? 0.0 : pts_.t.back();
  S.max_abs_xd = pts_.max_xd;
  S.max_abs_d = pts_.max_d;
  S.steps = count_.steps;
  S.rhs_evals = count_.rhs_evals;
  S.plant_solver = s_.sim.monitor == Monitor::fixed_step ? "fixed-step" : "dopri5";
  S.trig_math = "libm";
  // No counterpart in the baselines' designs (eqs. 33, 56, 57 are the proposed laws').
  S.worst_eq57_residual = S.worst_eq33_residual = S.worst_eq56_residual = std::nan("");
  S.max_abs_varpi_dot = std::nan("");
  if (S.status == RunStatus::ok) {
    S.settling_time_e1_s = enter_and_stay(pts_.t, pts_.abs_e1, s_.sim.settle_band * pts_.max_xd);
    S.band_5pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.05 * pts_.max_xd);
    S.band_1pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.01 * pts_.max_xd);
    S.band_05pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.005 * pts_.max_xd);
    if (c_.design != Design::fts && c_.design != Design::rbfnn)
      S.observer_settling_s = enter_and_stay(pts_.t, pts_.abs_dtilde, s_.sim.observer_band * pts_.max_d);
  } else {
    S.saving_percent = std::nan("");
  }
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
  if (s.sim.monitor == Monitor::continuous)
    detail::simulate_baseline_continuous(s, c, r, record);
  else
    BaselineLoop(s, c, r, record).run();
  r.run.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ftaudit::sim
