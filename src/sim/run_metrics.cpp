#include "src/sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "src/core/stats.hpp"

namespace ftaudit::sim {
namespace {

constexpr double kLemma5 = 0.2785;  // Lemma 5: 0 <= |x| - x tanh(x/k) <= 0.2785 k

template <class T>
T total_V(const VirtualLaw& L, const T& x1, const T& x2, const T& t) {
  const int r = L.r;
  auto V = [r](const Barrier& b, const T& e) {
    const double k2r = b.k2r(value(e));
    return log(T(k2r) / (T(k2r) - ipow(e, 2 * r))) / T(2.0 * r);
  };
  const T e1 = x1 - L.ref.xd(t);
  const T e2 = x2 - L.alpha1(x1, t);
  return V(L.b1, e1) + V(L.b2, e2);
}

}  // namespace

RunMetrics::RunMetrics(const Scenario& s, const VirtualLaw& law, const Plant& truth, bool check_consistency)
    : s_(s),
      law_(law),
      truth_(truth),
      truth_is_model_(s.plant.f1_scale == 1.0 && s.plant.g1_scale == 1.0 && s.plant.f2_scale == 1.0 &&
                      s.plant.g2_scale == 1.0),
      check_consistency_(check_consistency) {
  const auto npts = static_cast<std::size_t>(static_cast<long>(s.sim.t_end / s.sim.output_dt) + 4) * 2;
  pts_.t.reserve(npts);
  pts_.abs_e1.reserve(npts);
  pts_.abs_dtilde.reserve(npts);
}

double RunMetrics::true_x1dot(const Point& p, const double* y) const {
  if (truth_is_model_) return p.E.f1 + p.E.g1 * y[1];
  const Plant::AtX1 P1 = truth_.at_x1(y[0]);
  return P1.f1 + P1.g1 * y[1];
}

double RunMetrics::true_x2dot(const Point& p, const double* y, double u) const {
  if (truth_is_model_) return p.E.f2 + p.E.g2 * u + p.d;
  const Plant::AtX2 P2 = truth_.at_x2(y[0], y[1]);
  return P2.f2 + P2.g2 * u + p.d;
}

void RunMetrics::record(const Point& p, const double* y, double u, long ne, bool record) {
  const double ae1 = std::fabs(p.e[0]), ae2 = std::fabs(p.e[1]);
  sum_.max_abs_e1 = std::max(sum_.max_abs_e1, ae1);
  sum_.max_abs_e2 = std::max(sum_.max_abs_e2, ae2);
  const double m1 = law_.barrier(0).margin(p.e[0]), m2 = law_.barrier(1).margin(p.e[1]);
  if (pts_.t.empty() || m1 < sum_.margin_e1) {
    sum_.margin_e1 = m1;
    sum_.t_margin_e1 = p.t;
  }
  if (pts_.t.empty() || m2 < sum_.margin_e2) {
    sum_.margin_e2 = m2;
    sum_.t_margin_e2 = p.t;
  }
  if (!(m1 > 0.0) || !(m2 > 0.0)) sum_.constraints_ok = false;
  max_xd_ = std::max(max_xd_, std::fabs(p.xd));
  max_d_ = std::max(max_d_, std::fabs(p.d));
  const double dtil = y[2] - p.d;
  const double x1dot = true_x1dot(p, y);
  {
    const double e1dot = x1dot - p.E.xd_dot;
    const E1Sign& q = prev_e1_;
    if (!pts_.t.empty() && p.t > q.t && ((p.e[0] > 0.0 && q.e1 < 0.0) || (p.e[0] < 0.0 && q.e1 > 0.0)) &&
        std::fabs(e1dot) >= 1e-6 && std::fabs(q.e1dot) >= 1e-6 && (e1dot > 0.0) == (q.e1dot > 0.0))
      ++sum_.e1_transversal_crossings;
    prev_e1_ = {p.e[0], e1dot, p.t};
  }
  pts_.t.push_back(p.t);
  pts_.abs_e1.push_back(ae1);
  pts_.abs_dtilde.push_back(std::fabs(dtil));
  sum_.max_abs_varpi = std::max(sum_.max_abs_varpi, std::fabs(p.varpi));
  if (prev_.have && ne == prev_.events && p.t > prev_.t && p.rho == prev_.rho)
    sum_.max_abs_varpi_dot = std::max(sum_.max_abs_varpi_dot, std::fabs(p.varpi - prev_.varpi) / (p.t - prev_.t));
  prev_ = {true, p.t, p.varpi, p.rho, ne};
  // eq. 57 holds where eq. 50 does (|varpi - u| <= rho|u| + h), with the true plant = model.
  if (p.cond <= 0.0) {
    sum_.worst_eq57_residual = std::max(sum_.worst_eq57_residual, eq57_residual(p, y, u, x1dot));
    ++eq57_points_;
  }
  if (check_consistency_) consistency(p, y, u);
  if (record) {
    auto& tr = traj_;
    tr.t.push_back(p.t);
    tr.x1.push_back(p.x[0]);
    tr.x2.push_back(p.x[1]);
    tr.xd.push_back(p.xd);
    tr.e1.push_back(p.e[0]);
    tr.e2.push_back(p.e[1]);
    tr.d.push_back(p.d);
    tr.dhat.push_back(p.dhat);
    tr.u.push_back(u);
    tr.varpi.push_back(p.varpi);
    tr.V.push_back(law_.barrier(0).V(p.e[0]) + law_.barrier(1).V(p.e[1]));
  }
}

double RunMetrics::eq57_residual(const Point& p, const double* y, double u, double x1dot) const {
  // V2' along the true closed loop vs the right-hand side of eq. 57.
  const int r = s_.control.r;
  const auto& E = p.E;
  const double x2dot = true_x2dot(p, y, u);
  // alpha_1 depends on (x1, t) only: along the true flow its derivative equals the
  // controller's E.alpha1_dot whenever the true x1' is the model's (no f1/g1 mismatch).
  const double x1dot_model = E.f1 + E.g1 * y[1];
  const double a1dot = x1dot == x1dot_model ? E.alpha1_dot : law_.alpha1(Dual(y[0], x1dot), Dual(p.t, 1.0)).d;
  const double V1dot = E.Omega1 * ipow(E.e1, 2 * r - 1) * (x1dot - E.xd_dot);
  const double V2dot = V1dot + E.Omega2 * ipow(E.e2, 2 * r - 1) * (x2dot - a1dot);
  const double rhs = law_.decay_terms(E) + E.Omega2 * ipow(E.e2, 2 * r - 1) * (p.d - p.dhat) +
                     E.Omega2 * E.g2 * (kLemma5 * s_.trigger.kappa + 0.5 * p.h * p.h);
  // Normalised so that rounding does not look like a violation: > 0 means eq. 57 fails.
  return (V2dot - rhs) / std::max({1.0, std::fabs(V2dot), std::fabs(rhs)});
}

void RunMetrics::consistency(const Point& p, const double* y, double u) {
  // eq. 33: V1' from the closed loop (true flow) vs the paper's expression.
  const int r = s_.control.r;
  const auto& E = p.E;
  const double x1dot = true_x1dot(p, y);
  const double x2dot = true_x2dot(p, y, u);
  const double V1dot = E.Omega1 * ipow(E.e1, 2 * r - 1) * (x1dot - E.xd_dot);
  const double e33 = law_.eq33(E);
  const double scale33 = std::fabs(V1dot) + std::fabs(e33) + 1e-12;
  sum_.worst_eq33_residual = std::max(sum_.worst_eq33_residual, std::fabs(V1dot - e33) / scale33);
  // eq. 56: V2' by forward AD of V1 + V2 along the true flow vs the expression of eq. 56.
  const Dual Vd = total_V(law_, Dual(y[0], x1dot), Dual(y[1], x2dot), Dual(p.t, 1.0));
  const double z = E.Omega2 * ipow(E.e2, 2 * r - 1);
  const double a1dot_true = law_.alpha1(Dual(y[0], x1dot), Dual(p.t, 1.0)).d;
  const double e56 = V1dot + z * truth_.f2(y[0], y[1]) + z * truth_.g2(y[0], y[1]) * u + z * p.d - z * a1dot_true;
  const double scale56 = std::fabs(Vd.d) + std::fabs(e56) + 1e-12;
  sum_.worst_eq56_residual = std::max(sum_.worst_eq56_residual, std::fabs(Vd.d - e56) / scale56);
}

Summary RunMetrics::finish(bool run_ok, Trajectory& tr) {
  Summary S = sum_;
  S.max_abs_xd = max_xd_;
  S.max_abs_d = max_d_;
  S.t_final = pts_.t.empty() ? 0.0 : pts_.t.back();
  if (run_ok) {
    S.settling_time_e1_s = enter_and_stay(pts_.t, pts_.abs_e1, s_.sim.settle_band * max_xd_);
    S.band_5pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.05 * max_xd_);
    S.band_1pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.01 * max_xd_);
    S.band_05pct_s = enter_and_stay(pts_.t, pts_.abs_e1, 0.005 * max_xd_);
    S.observer_settling_s = enter_and_stay(pts_.t, pts_.abs_dtilde, s_.sim.observer_band * max_d_);
  }
  if (eq57_points_ == 0) S.worst_eq57_residual = 0.0;
  tr = std::move(traj_);
  return S;
}

}  // namespace ftaudit::sim
