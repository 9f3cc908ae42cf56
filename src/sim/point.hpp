#pragma once
// The controller at one instant (t, state, held u): the virtual laws (eqs. 32, 55), the
// adaptive thresholds (eqs. 48-49), varpi (eq. 47) and the event condition
// |varpi - u| - (rho |u| + h) (>= 0 fires), with the true disturbance d(t).
#include <limits>

#include "src/control/trigger.hpp"
#include "src/control/virtual_law.hpp"
#include "src/core/vector_trig.hpp"
#include "src/model/plant.hpp"

namespace ftaudit::sim {

/// Everything the controller and the metrics see at one instant.
struct Point {
  double t, x1, x2, dhat, d, xd, e1, e2, e2dot, Omega1, Omega2, alpha1, alpha1_dot, ubar, rho, h, varpi, cond;
  VirtualLaw::Eval E;
};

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
    const bool same_state = memo_ok_ && t == memo_.t && y[0] == memo_.x1 && y[1] == memo_.x2 && y[2] == memo_.dhat;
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
    p.x1 = y[0];
    p.x2 = y[1];
    p.dhat = y[2];
    const TrigPoint& q = trig_at(t, y[0], y[1]);
    if (!keep_law) p.E = law_.eval(y[0], y[1], y[2], q.wt, q.x1, q.x2);
    const auto& E = p.E;
    p.d = d_at(t, y[0], y[1]);
    p.xd = E.xd;
    p.e1 = E.e1;
    p.e2 = E.e2;
    p.Omega1 = E.Omega1;
    p.Omega2 = E.Omega2;
    p.alpha1 = E.alpha1;
    p.alpha1_dot = E.alpha1_dot;
    p.ubar = E.ubar;
    // Delta(e2) = d|e2|/dt from measured signals (d_hat for d).
    const double e2dot = E.f2 + E.g2 * u + p.dhat - E.alpha1_dot;
    p.e2dot = e2dot;
    const double delta = (E.e2 > 0.0 ? e2dot : (E.e2 < 0.0 ? -e2dot : 0.0));
    const Thresholds th = trig_.thresholds(E.e2, delta);
    p.rho = th.rho;
    p.h = th.h;
    p.varpi = trig_.varpi(E.e2, E.ubar, th.rho);
    p.cond = Trigger::condition(p.varpi, u, th);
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
