#include "src/sim/simulate_n.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "src/core/error.hpp"
#include "src/core/stats.hpp"
#include "src/sim/loop_n.hpp"
#include "src/sim/sample_grid.hpp"
#include "src/sim/track_setup.hpp"
#include "src/solvers/sundials_context.hpp"

namespace ftaudit::sim::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The n = 2 Plant whose d(t), d'(t) are p's (the ObserverTrack reads them from a Plant).
Plant disturbance_source(const OrderNPlant& p) {
  PlantParams q;
  q.J = 1.0 / p.scale_d();
  return Plant::model(Example::robot_arm, q, p.dist);  // d/J = d * scale_d
}

}  // namespace

LoopN::LoopN(const Scenario& s, RunResultN& out, bool record, const PartsN& parts)
    : s_(s),
      out_(out),
      record_(record),
      parts_(parts),
      truth_(true_plant_n(s)),
      law_(make_laws_n(s)),
      trig_{s.trigger, s.control.r},
      obs_{s.observer},
      updates_(s.sim, record ? &out.events : nullptr),
      sys_(LoopModelN{truth_, law_, trig_, obs_, s.observer.form == ObserverForm::implementable},
           s.sim.monitor == Monitor::continuous && s.trigger.mode != TriggerMode::ttm,
           s.trigger.mode == TriggerMode::aetm) {}

void LoopN::fail(RunStatus st, const std::string& msg, double t, const double* y) {
  if (failed_) return;
  failed_ = true;
  SummaryN& S = out_.summary;
  S.status = st;
  S.message = msg;
  S.fail_t = t;
  S.fail_state.assign(y, y + truth_.n);
  double dh = kNaN;
  if (!sys_.dhat(t, y, dh)) dh = kNaN;
  S.fail_state.push_back(dh);
}

std::optional<Trigger::Decision> LoopN::observe(double t, const double* y, At at) {
  SummaryN& S = out_.summary;
  double dhat = 0.0;
  if (!sys_.dhat(t, y, dhat)) {
    fail(RunStatus::solver_failure, sys_.message(), t, y);
    return std::nullopt;
  }
  const double d = truth_.d(t);
  for (int i = 0; i < sys_.ny(); ++i)
    if (!std::isfinite(y[i])) {
      fail(RunStatus::non_finite, "non-finite state", t, y);
      return std::nullopt;
    }
  const ClosedLoopN::Seen seen = sys_.see(t, y, dhat);
  const BacksteppingN::Eval& E = seen.E;
  const bool first = pts_.t.empty();
  for (int i = 1; i <= truth_.n; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    const Barrier& b = law_.step(i).b;
    const double m = b.margin(E.e[k]);
    S.margin_e[k] = first ? m : std::min(S.margin_e[k], m);
    S.max_abs_e[k] = std::max(S.max_abs_e[k], std::fabs(E.e[k]));
    if (!b.inside(E.e[k])) {
      S.constraints_ok = false;
      char buf[160];
      std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) at %s", i, i, E.e[k],
                    at == At::event ? "an event" : "a sampling instant");
      fail(RunStatus::non_finite, buf, t, y);
      return std::nullopt;
    }
  }
  const auto kn = static_cast<std::size_t>(truth_.n - 1);
  const Trigger::Decision& D = seen.D;
  if (!std::isfinite(D.varpi) || !std::isfinite(E.ubar)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "non-finite control (u_bar = %g, alpha_%d' = %g, e1 = %g)", E.ubar, truth_.n - 1,
                  E.alpha_dot[kn - 1], E.e[0]);
    fail(RunStatus::non_finite, buf, t, y);
    return std::nullopt;
  }
  for (int i = 1; i < truth_.n; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    S.max_abs_alpha[k] = std::max(S.max_abs_alpha[k], std::fabs(E.alpha[k]));
  }
  S.max_abs_ubar = std::max(S.max_abs_ubar, std::fabs(E.ubar));
  const BacksteppingN::Values res = law_.step_residuals(E);
  for (int i = 1; i < truth_.n; ++i) {
    const auto k = static_cast<std::size_t>(i - 1);
    S.worst_step_residual[k] = std::max(S.worst_step_residual[k], res[k]);
  }
  if (!first && D.cond <= 0.0)
    S.worst_eq57_residual =
        std::max(S.worst_eq57_residual, law_.last_step_residual(E, sys_.u(), d, dhat, s_.trigger.kappa, D.th.h));
  if (!first) {
    const double a = std::fabs(E.e[0]);
    auto& m = at == At::event ? S.min_abs_e1_at_event : S.min_abs_e1_at_sample;
    m = std::min(m.value_or(std::numeric_limits<double>::infinity()), a);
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
    for (int i = 0; i < truth_.n; ++i) {
      tr.x[static_cast<std::size_t>(i)].push_back(y[i]);
      tr.e[static_cast<std::size_t>(i)].push_back(E.e[static_cast<std::size_t>(i)]);
    }
  }
  return D;
}

bool LoopN::fire(double t, double varpi, const double* y) {
  // Under continuous monitoring the update repeats at t while the condition holds under the
  // new u (with zero thresholds the infimum of eq. 47 is t_k itself), as for n = 2.
  const bool event = sys_.nroots() > truth_.n;
  for (;;) {
    sys_.hold(varpi);
    if (const auto stop = updates_.add(t, varpi)) {
      fail(RunStatus::zeno_guard, *stop, t, y);
      return false;
    }
    double dhat = 0.0;
    if (!event || !sys_.dhat(t, y, dhat)) return true;
    const Trigger::Decision D = sys_.see(t, y, dhat).D;
    if (!(D.cond >= 0.0) || !std::isfinite(D.varpi)) return true;
    varpi = D.varpi;
  }
}

bool LoopN::sample(double t, bool last) {
  const bool first = pts_.t.empty();
  const auto D = observe(t, x_.data(), At::sample);
  if (!D) return false;
  const bool go = !last && (first || s_.trigger.mode == TriggerMode::ttm || D->cond >= 0.0);
  if (go && !fire(t, D->varpi, x_.data())) return false;
  if (record_) out_.trajectory.u.push_back(sys_.u());
  return true;
}

bool LoopN::advance(FixedStepper& stepper, double t0, double t1) {
  auto rhs = [this](double t, const double* x, double* dx) {
    std::fill(dx, dx + std::tuple_size_v<State>, 0.0);
    sys_.rhs(t, x, dx);
  };
  stepper.step(rhs, t0, t1 - t0, x_.data());
  ++steps_;
  return true;
}

void LoopN::run() {
  SummaryN& S = out_.summary;
  S.n = truth_.n;
  S.max_abs_e.assign(static_cast<std::size_t>(truth_.n), 0.0);
  S.margin_e.assign(static_cast<std::size_t>(truth_.n), 0.0);
  S.max_abs_alpha.assign(static_cast<std::size_t>(truth_.n - 1), 0.0);
  S.worst_step_residual.assign(static_cast<std::size_t>(truth_.n - 1), -std::numeric_limits<double>::infinity());
  S.worst_eq57_residual = -std::numeric_limits<double>::infinity();
  if (record_) {
    out_.trajectory.x.assign(static_cast<std::size_t>(truth_.n), {});
    out_.trajectory.e.assign(static_cast<std::size_t>(truth_.n), {});
  }
  const auto x0 = initial_state_n(s_);
  std::copy(x0.begin(), x0.end(), x_.begin());
  if (s_.observer.form == ObserverForm::implementable) {
    x_[static_cast<std::size_t>(truth_.n)] = s_.init.dhat;
    x_[static_cast<std::size_t>(truth_.n + 1)] =
        x_[static_cast<std::size_t>(truth_.n - 1)];  // z(0) = the measured x_n(0)
  }
  const SundialsContext ctx;
  if (!ctx.ok()) {
    fail(RunStatus::solver_failure, "SUNContext_Create failed", 0.0, x_.data());
    finish();
    return;
  }
  const Plant dsrc = disturbance_source(truth_);
  if (s_.observer.form == ObserverForm::literal) {
    track_ = make_track(s_, obs_, dsrc, ctx.get());
    sys_.set_track(track_.get());
  }
  if (s_.sim.monitor != Monitor::fixed_step) {
    run_adaptive(ctx.get());
  } else {
    FixedStepper stepper(s_.sim.integrator, x_.size());
    for_each_sample(
        s_.sim.Ts, s_.sim.t_end, [this](double t, bool last) { return sample(t, last); },
        [this, &stepper](double t0, double t1) { return advance(stepper, t0, t1); });
  }
  S.steps = steps_ + (track_ ? track_->steps() : 0);
  S.rhs_evals = sys_.rhs_evals();
  S.root_evals = sys_.root_evals();
  S.law_evals = sys_.law_evals();
  sys_.set_track(nullptr);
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
  const double lowest = -std::numeric_limits<double>::infinity();
  if (S.worst_eq57_residual == lowest) S.worst_eq57_residual = 0.0;
  for (double& w : S.worst_step_residual)
    if (w == lowest) w = 0.0;
}

}  // namespace ftaudit::sim::detail

namespace ftaudit::sim {

RunResultN simulate_n(const Scenario& s, bool record, const PartsN& parts) {
  validate(s);
  if (!is_order_n(s.example))
    throw InvalidParameter("example", to_string(s.example), "chain | motor-arm (the order-n loop)");
  const auto t0 = std::chrono::steady_clock::now();
  RunResultN r;
  detail::LoopN(s, r, record, parts).run();
  r.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ftaudit::sim
