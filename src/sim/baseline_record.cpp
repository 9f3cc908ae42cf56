#include "src/sim/baseline_record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/core/stats.hpp"
#include "src/scenario/components.hpp"

namespace ftaudit::sim::detail {

BaselineRecord::BaselineRecord(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record)
    : s_(s),
      c_(c),
      out_(out),
      record_(record),
      truth_(true_plant(s)),
      trig_{s.trigger, s.control.r},
      updates_(s.sim, record ? &out.run.events : nullptr) {}

bool BaselineRecord::update(double t, double u, const double* y) {
  if (const auto stop = updates_.add(t, u)) {
    fail(RunStatus::zeno_guard, *stop, t, y);
    return false;
  }
  return true;
}

void BaselineRecord::fail(RunStatus st, const std::string& msg, double t, const double* y) {
  if (failed_) return;
  failed_ = true;
  Summary& S = out_.run.summary;
  S.status = st;
  S.message = msg;
  S.fail_t = t;
  S.fail_state.assign(y, y + 2);
}

std::optional<BaselineController::Eval> BaselineRecord::check(double t, const double* y, double u, const char* where) {
  Summary& S = out_.run.summary;
  for (std::size_t i = 0; i < 2 + c_.states(); ++i)
    if (!std::isfinite(y[i])) {
      fail(RunStatus::non_finite, "non-finite state", t, y);
      return std::nullopt;
    }
  const BaselineController::Eval E = c_.eval(t, y[0], y[1], y + 2, u, nullptr);
  const bool first = pts_.t.empty();
  for (int i = 0; i < 2; ++i) {
    const double m = i == 0 ? E.margin1 : E.margin2, e = i == 0 ? E.e1 : E.e2;
    double& margin = i == 0 ? S.margin_e1 : S.margin_e2;
    if (first || m < margin) margin = m, (i == 0 ? S.t_margin_e1 : S.t_margin_e2) = t;
    double& mx = i == 0 ? S.max_abs_e1 : S.max_abs_e2;
    mx = std::max(mx, std::fabs(e));
    if (!(m > 0.0)) {
      S.constraints_ok = false;
      char buf[160];
      std::snprintf(buf, sizeof buf, "e%d reached the barrier (e%d = %.17g) at %s", i + 1, i + 1, e, where);
      fail(RunStatus::non_finite, buf, t, y);
      return std::nullopt;
    }
  }
  return E;
}

bool BaselineRecord::record(double t, const double* y, const BaselineController::Eval& E, double varpi,
                            bool on_trajectory) {
  Summary& S = out_.run.summary;
  if (!std::isfinite(varpi) || !std::isfinite(E.ubar)) {
    fail(RunStatus::non_finite, "non-finite control (u_bar = " + std::to_string(E.ubar) + ")", t, y);
    return false;
  }
  const double d = truth_.d(t);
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
    for (std::size_t j = 0; j < n1; ++j) w1 += y[3 + j] * y[3 + j];
    for (std::size_t j = 0; j < n2; ++j) w2 += y[3 + n1 + j] * y[3 + n1 + j];
    tr.norm_W1.push_back(std::sqrt(w1));
    tr.norm_W2.push_back(std::sqrt(w2));
    tr.bound_W1.push_back(E.norm_S1 * std::fabs(E.s1) / s_.baseline.nn_sigma);
    tr.bound_W2.push_back(E.norm_S2 * std::fabs(E.s2) / s_.baseline.nn_sigma);
  }
  if (record_ && on_trajectory) {
    Trajectory& T = out_.run.trajectory;
    T.t.push_back(t), T.x1.push_back(y[0]), T.x2.push_back(y[1]), T.xd.push_back(E.xd);
    T.e1.push_back(E.e1), T.e2.push_back(E.e2), T.d.push_back(d), T.dhat.push_back(E.dhat);
    T.varpi.push_back(varpi), T.V.push_back(E.V);
  }
  return true;
}

void BaselineRecord::finish(const std::string& solver, long steps, long rhs_evals) {
  Summary& S = out_.run.summary;
  updates_.write_to(S);
  S.t_final = pts_.t.empty() ? 0.0 : pts_.t.back();
  S.max_abs_xd = pts_.max_xd;
  S.max_abs_d = pts_.max_d;
  S.steps = steps;
  S.rhs_evals = rhs_evals;
  S.plant_solver = solver;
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

}  // namespace ftaudit::sim::detail
