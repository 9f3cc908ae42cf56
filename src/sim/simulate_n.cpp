#include "src/sim/simulate_n.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <boost/numeric/odeint.hpp>

#include "src/control/observer.hpp"
#include "src/control/trigger.hpp"
#include "src/core/error.hpp"
#include "src/core/stats.hpp"
#include "src/observer/observer_track.hpp"
#include "src/scenario/components.hpp"
#include "src/sim/control_updates.hpp"
#include "src/sim/sample_grid.hpp"
#include "src/sim/track_setup.hpp"
#include "src/solvers/sundials_context.hpp"

namespace ftaudit::sim {
namespace {

using State = std::array<double, BacksteppingN::kMaxN>;

/// x' of the true plant under the held u.
struct PlantRhs {
  const OrderNPlant& P;
  double u;
  void operator()(const State& x, State& dx, double t) const {
    dx.fill(0.0);
    const int n = P.n;
    for (int i = 1; i < n; ++i)
      dx[static_cast<std::size_t>(i - 1)] = P.f(i, x.data()) + P.g(i, x.data()) * x[static_cast<std::size_t>(i)];
    dx[static_cast<std::size_t>(n - 1)] = P.f(n, x.data()) + P.g(n, x.data()) * u + P.d(t);
  }
};

/// Thrown by the step observer: the state left the barriers (or the step budget ran out).
struct StopIntegration {
  double t;
  State x;
  std::string why;
};

/// The n = 2 Plant whose d(t), d'(t) are p's (the ObserverTrack reads them from a Plant).
Plant disturbance_source(const OrderNPlant& p) {
  PlantParams q;
  q.J = 1.0 / p.scale_d();
  return Plant::model(Example::robot_arm, q, p.dist);  // d/J = d * scale_d
}

class LoopN {
 public:
  LoopN(const Scenario& s, RunResultN& out, bool record)
      : s_(s),
        out_(out),
        record_(record),
        truth_(true_plant_n(s)),
        law_(make_laws_n(s)),
        trig_{s.trigger, s.control.r},
        n_(truth_.n),
        updates_(s.sim, record ? &out.events : nullptr) {}

  void run();

 private:
  bool sample(double t, bool last);
  bool advance(double t0, double t1);
  void fail(RunStatus st, const std::string& msg, double t, const State& x, double dhat);
  void finish();

  const Scenario& s_;
  RunResultN& out_;
  bool record_;
  OrderNPlant truth_;
  BacksteppingN law_;
  Trigger trig_;
  int n_;
  ControlUpdates updates_;
  State x_{};
  double u_ = 0.0;
  std::unique_ptr<ObserverTrack> track_;
  struct Samples {  // at the sampling instants
    std::vector<double> t, abs_e1, abs_dtilde;
    double prev_e1 = 0.0, max_xd = 0.0, max_d = 0.0;
  } pts_;
  long steps_ = 0;
  bool failed_ = false;
};

void LoopN::fail(RunStatus st, const std::string& msg, double t, const State& x, double dhat) {
  if (failed_) return;
  failed_ = true;
  SummaryN& S = out_.summary;
  S.status = st;
  S.message = msg;
  S.fail_t = t;
  S.fail_state.assign(x.begin(), x.begin() + n_);
  S.fail_state.push_back(dhat);
}

bool LoopN::sample(double t, bool last) {
  SummaryN& S = out_.summary;
  if (!track_->ensure(t)) {
    fail(RunStatus::solver_failure, "FTDO: " + track_->message(), t, x_, std::nan(""));
    return false;
  }
  const double dhat = track_->dhat(t), d = truth_.d(t);
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(x_[static_cast<std::size_t>(i)])) {
      fail(RunStatus::non_finite, "non-finite state", t, x_, dhat);
      return false;
    }
  const BacksteppingN::Eval E = law_.eval(t, x_.data(), dhat);
  for (int i = 1; i <= n_; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    const Barrier& b = law_.step(i).b;
    const double m = b.margin(E.e[k]);
    S.margin_e[k] = pts_.t.empty() ? m : std::min(S.margin_e[k], m);
    S.max_abs_e[k] = std::max(S.max_abs_e[k], std::fabs(E.e[k]));
    if (!b.inside(E.e[k])) {
      S.constraints_ok = false;
      char buf[160];
      std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) at a sampling instant", i, i, E.e[k]);
      fail(RunStatus::non_finite, buf, t, x_, dhat);
      return false;
    }
  }
  const auto kn = static_cast<std::size_t>(n_ - 1);
  const double en = E.e[kn];
  const double endot = E.f[kn] + E.g[kn] * u_ + dhat - E.alpha_dot[kn - 1];
  const Trigger::Decision D = trig_.decide(en, endot, E.ubar, u_);
  const double varpi = D.varpi, cond = D.cond;
  if (!std::isfinite(varpi) || !std::isfinite(E.ubar)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "non-finite control (u_bar = %g, alpha_%d' = %g, e1 = %g)", E.ubar, n_ - 1,
                  E.alpha_dot[kn - 1], E.e[0]);
    fail(RunStatus::non_finite, buf, t, x_, dhat);
    return false;
  }
  for (int i = 1; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    S.max_abs_alpha[k] = std::max(S.max_abs_alpha[k], std::fabs(E.alpha[k]));
  }
  S.max_abs_ubar = std::max(S.max_abs_ubar, std::fabs(E.ubar));
  const BacksteppingN::Values res = law_.step_residuals(E);
  for (int i = 1; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    S.worst_step_residual[k] = std::max(S.worst_step_residual[k], res[k]);
  }
  const bool first = pts_.t.empty();
  if (!first && cond <= 0.0)
    S.worst_eq57_residual =
        std::max(S.worst_eq57_residual, law_.last_step_residual(E, u_, d, dhat, s_.trigger.kappa, D.th.h));
  if (!first) {
    S.min_abs_e1_at_sample = std::min(S.min_abs_e1_at_sample.value_or(HUGE_VAL), std::fabs(E.e[0]));
    if ((E.e[0] > 0.0 && pts_.prev_e1 < 0.0) || (E.e[0] < 0.0 && pts_.prev_e1 > 0.0)) ++S.e1_sign_changes;
  }
  pts_.prev_e1 = E.e[0];
  pts_.t.push_back(t);
  pts_.abs_e1.push_back(std::fabs(E.e[0]));
  pts_.abs_dtilde.push_back(std::fabs(d - dhat));
  pts_.max_xd = std::max(pts_.max_xd, std::fabs(E.xd));
  pts_.max_d = std::max(pts_.max_d, std::fabs(d));
  if (record_) {
    TrajectoryN& tr = out_.trajectory;
    tr.t.push_back(t);
    tr.xd.push_back(E.xd);
    tr.d.push_back(d);
    tr.dhat.push_back(dhat);
    for (int i = 0; i < n_; ++i) {
      tr.x[static_cast<std::size_t>(i)].push_back(x_[static_cast<std::size_t>(i)]);
      tr.e[static_cast<std::size_t>(i)].push_back(E.e[static_cast<std::size_t>(i)]);
    }
  }
  const bool fire = !last && (first || s_.trigger.mode == TriggerMode::ttm || cond >= 0.0);
  if (fire) {
    u_ = varpi;
    if (const auto stop = updates_.add(t, u_)) {
      fail(RunStatus::zeno_guard, *stop, t, x_, dhat);
      return false;
    }
  }
  if (record_) out_.trajectory.u.push_back(u_);
  return true;
}

bool LoopN::advance(double t0, double t1) {
  namespace odeint = boost::numeric::odeint;
  const PlantRhs rhs{truth_, u_};
  if (s_.sim.monitor == Monitor::fixed_step) {
    odeint::runge_kutta4<State> rk4;
    rk4.do_step(rhs, x_, t0, t1 - t0);
    ++steps_;
    return true;
  }
  auto stepper = odeint::make_controlled(s_.sim.atol, s_.sim.rtol, odeint::runge_kutta_dopri5<State>());
  auto check = [&](const State& x, double t) {
    if (t == t0) return;
    if (++steps_ > s_.sim.max_steps) throw StopIntegration{t, x, "step budget sim.max_steps exhausted"};
    const BacksteppingN::Eval E = law_.eval(t, x.data(), 0.0);  // e_i do not depend on d_hat
    for (int i = 1; i <= n_; ++i)
      if (!law_.step(i).b.inside(E.e[static_cast<std::size_t>(i - 1)])) {
        double& margin = out_.summary.margin_e[static_cast<std::size_t>(i - 1)];
        margin = std::min(margin, law_.step(i).b.margin(E.e[static_cast<std::size_t>(i - 1)]));  // <= 0
        char buf[160];
        std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) between samples", i, i,
                      E.e[static_cast<std::size_t>(i - 1)]);
        throw StopIntegration{t, x, buf};
      }
  };
  try {
    odeint::integrate_adaptive(stepper, rhs, x_, t0, t1, (t1 - t0) / 4.0, check);
  } catch (const StopIntegration& stop) {
    out_.summary.constraints_ok = stop.why.find("barrier") == std::string::npos && out_.summary.constraints_ok;
    const double dhat = track_->ensure(stop.t) ? track_->dhat(stop.t) : std::nan("");
    fail(stop.why.find("barrier") != std::string::npos ? RunStatus::non_finite : RunStatus::solver_failure, stop.why,
         stop.t, stop.x, dhat);
    return false;
  }
  return true;
}

void LoopN::run() {
  SummaryN& S = out_.summary;
  S.n = n_;
  S.max_abs_e.assign(static_cast<std::size_t>(n_), 0.0);
  S.margin_e.assign(static_cast<std::size_t>(n_), 0.0);
  S.max_abs_alpha.assign(static_cast<std::size_t>(n_ - 1), 0.0);
  S.worst_step_residual.assign(static_cast<std::size_t>(n_ - 1), -HUGE_VAL);
  S.worst_eq57_residual = -HUGE_VAL;
  if (record_) {
    out_.trajectory.x.assign(static_cast<std::size_t>(n_), {});
    out_.trajectory.e.assign(static_cast<std::size_t>(n_), {});
  }
  const auto x0 = initial_state_n(s_);
  std::copy(x0.begin(), x0.end(), x_.begin());
  const SundialsContext ctx;
  if (!ctx.ok()) {
    fail(RunStatus::solver_failure, "SUNContext_Create failed", 0.0, x_, s_.init.dhat);
    finish();
    return;
  }
  const Plant dsrc = disturbance_source(truth_);
  track_ = make_track(s_, Observer{s_.observer}, dsrc, ctx.get());
  for_each_sample(
      s_.sim.Ts, s_.sim.t_end, [this](double t, bool last) { return sample(t, last); },
      [this](double t0, double t1) { return advance(t0, t1); });
  S.steps = steps_ + track_->steps();
  track_.reset();  // before ctx
  finish();
}

void LoopN::finish() {
  SummaryN& S = out_.summary;
  Summary U;
  updates_.write_to(U);
  S.events = U.events;
  S.ttm_updates = U.ttm_updates;
  S.saving_percent = U.saving_percent;
  S.min_inter_event_s = U.min_inter_event_s;
  S.max_abs_u = U.max_abs_u;
  S.t_final = pts_.t.empty() ? 0.0 : pts_.t.back();
  if (S.status == RunStatus::ok) {
    S.band_5pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.05 * pts_.max_xd);
    S.band_1pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.01 * pts_.max_xd);
    S.band_05pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.005 * pts_.max_xd);
    S.observer_settling_s = enter_and_stay(pts_.t, pts_.abs_dtilde, s_.sim.observer_band * pts_.max_d);
  }
  if (S.worst_eq57_residual == -HUGE_VAL) S.worst_eq57_residual = 0.0;
  for (double& w : S.worst_step_residual)
    if (w == -HUGE_VAL) w = 0.0;
}

}  // namespace

RunResultN simulate_n(const Scenario& s, bool record) {
  validate(s);
  if (!is_order_n(s.example))
    throw InvalidParameter("example", to_string(s.example), "chain | motor-arm (the order-n loop)");
  const auto t0 = std::chrono::steady_clock::now();
  RunResultN r;
  LoopN(s, r, record).run();
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ftaudit::sim
