#pragma once
// The controller at one instant (t, state, held u): the virtual laws (eqs. 32, 55), the
// adaptive thresholds (eqs. 48-49), varpi (eq. 47) and the event condition
// |varpi - u| - (rho |u| + h) (>= 0 fires), with the true disturbance d(t).
#include <array>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>

#include "src/control/trigger.hpp"
#include "src/control/virtual_law.hpp"
#include "src/core/vector_trig.hpp"
#include "src/model/plant.hpp"

namespace ftaudit::sim {

/// Everything the controller and the metrics see at one instant, per step i = 1..n at index
/// i - 1 (n = kN).
struct Point {
  static constexpr std::size_t kN = VirtualLaw::kN;
  double t;
  std::array<double, kN> x;                     // x_1..x_n
  double dhat, d, xd;                           // d_hat, the true d(t), x_d(t)
  std::array<double, kN> e, Omega;              // e_i (eq. 26), Omega_i (eq. 31)
  std::array<double, kN - 1> alpha, alpha_dot;  // alpha_i, alpha_i' (i = 1..n-1)
  double en_dot;                                // e_n' under the held u (the trigger's Delta)
  double ubar, rho, h, varpi, cond;             // eq. 55, eqs. 48-49, eq. 47, the event condition
  VirtualLaw::Eval E;
};

/// "e1 = ..., e2 = ..." (every error, lossless), for failure messages.
inline std::string errors_text(const Point& p) {
  std::string s;
  char buf[48];
  for (std::size_t k = 0; k < Point::kN; ++k) {
    std::snprintf(buf, sizeof buf, "%se%zu = %.17g", k ? ", " : "", k + 1, p.e[k]);
    s += buf;
  }
  return s;
}

/// The Point at (t, y) under u, with the last Point and the last sines and cosines
/// remembered. One per thread that evaluates points; the memo only saves work, it never
/// changes a bit of the result.
class PointEval {
 public:
  PointEval(const VirtualLaw& law, const Trigger& trig, const Plant& truth, TrigMath m)
      : law_(law), trig_(trig), truth_(truth), trigm_(m) {}

  /// The sines and cosines at (t, x1, x2) (TrigPoint), remembered for the last point.
  const TrigPoint& trig_at(double t, double x1, double x2) const {
    TrigMemo& m = trig_memo_;
    if (!(t == m.t && x1 == m.x1 && x2 == m.x2)) {
      m = {t, x1, x2, TrigPoint::at(law_.ref, truth_, t, x1, x2, trigm_), 0.0};
      m.d = truth_.d_of(m.q.sin_w1t, m.q.cos_w2t);
    }
    return m.q;
  }
  /// truth_.d(t), through trig_at().
  double d_at(double t, double x1, double x2) const {
    trig_at(t, x1, x2);
    return trig_memo_.d;
  }

  /// y: the full state (x1, x2, d_hat[, z]). The Point is the remembered one, valid until the
  /// next call (callers that keep it copy it). Identical arguments give the remembered Point.
  const Point& at(double t, const double* y, double u) const {
    const bool same_state = memo_ok_ && t == memo_.t && y[0] == memo_.x[0] && y[1] == memo_.x[1] && y[2] == memo_.dhat;
    if (same_state && u == memo_u_) return memo_;
    compute(memo_, same_state, t, y, u);
    memo_u_ = u;
    memo_ok_ = true;
    return memo_;
  }

 private:
  /// p at (t, y) under u, in place. With keep_law (the same instant and state, only u
  /// changed) p.E is kept and only the thresholds and the condition are computed again.
  void compute(Point& p, bool keep_law, double t, const double* y, double u) const {
    p.t = t;
    p.x = {y[0], y[1]};
    p.dhat = y[2];
    const TrigPoint& q = trig_at(t, y[0], y[1]);
    if (!keep_law) p.E = law_.eval(y[0], y[1], y[2], q.wt, q.x1, q.x2);
    const auto& E = p.E;
    p.d = d_at(t, y[0], y[1]);
    p.xd = E.xd;
    p.e = {E.e1, E.e2};
    p.Omega = {E.Omega1, E.Omega2};
    p.alpha = {E.alpha1};
    p.alpha_dot = {E.alpha1_dot};
    p.ubar = E.ubar;
    // Delta(e2) = d|e2|/dt from measured signals (d_hat for d).
    const double e2dot = E.f2 + E.g2 * u + p.dhat - E.alpha1_dot;
    p.en_dot = e2dot;
    const Trigger::Decision D = trig_.decide(E.e2, e2dot, E.ubar, u);
    p.rho = D.th.rho;
    p.h = D.th.h;
    p.varpi = D.varpi;
    p.cond = D.cond;
  }

  const VirtualLaw& law_;
  const Trigger& trig_;
  const Plant& truth_;
  TrigMath trigm_;
  struct TrigMemo {
    double t, x1, x2;
    TrigPoint q;
    double d;  // truth_.d(t)
  };
  mutable TrigMemo trig_memo_{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, {}, 0.0};
  mutable Point memo_{};
  mutable double memo_u_ = 0.0;
  mutable bool memo_ok_ = false;
};

}  // namespace ftaudit::sim
