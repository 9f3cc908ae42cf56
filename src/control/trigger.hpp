#pragma once
// Event trigger (eqs. 47-49), reconstructed from eqs. 50-54:
//   varpi(t) = -(1+rho) [ u_bar tanh(e2^{2r-1} u_bar / kappa) + e2^{2r-1} / (2 (1-rho)^2) ]   (eq. 47)
//   u(t) = varpi(t_k) on [t_k, t_{k+1}),  t_{k+1} = inf{ t > t_k : |varpi(t) - u(t)| >= rho|u| + h }
// While no event fires, varpi = (1 + xi2 rho) u + xi1 h with |xi1|, |xi2| <= 1 (eq. 50), whence
//   e2^{2r-1} u <= -|e2^{2r-1} u_bar| + 0.2785 kappa + h^2/2 <= e2^{2r-1} u_bar + 0.2785 kappa + h^2/2
// (eq. 53-54, Lemma 5 and Young's inequality h|z|/(1-rho) <= z^2/(2(1-rho)^2) + h^2/2).
// Adaptive thresholds (eqs. 48-49), Delta(e2) = d|e2|/dt (growth rate of the error):
//   rho = lambda1 eps^{sign Delta} (|e2| > Phi),  lambda2 eps^{sign Delta} (|e2| <= Phi)
//   h   = lambda3 eps^{sign Delta} (|e2| > Phi),  lambda4 eps^{sign Delta} (|e2| <= Phi)
// so a growing error (Delta > 0) tightens the thresholds by eps < 1 and a shrinking one
// relaxes them by 1/eps. Mode fixed: rho, h constants; mode ttm: update at every Ts.
// Switching functions: sign Delta = sign(e2) sign(e2'), so rho and h (aetm) stay constant
// wherever none of e2, e2', |e2| - Phi changes sign, and jump where one does; the event
// condition jumps with them (the root finder locates such a jump as the switch's zero).
#include <array>
#include <cmath>

#include "src/control/sigpow.hpp"
#include "src/model/params.hpp"

namespace ftaudit::sim {

struct Thresholds {
  double rho, h;
};

struct Trigger {
  TriggerParams p;
  int r = 1;
  double inv_epsilon = 1.0 / p.epsilon;  // the relaxing factor 1/eps, divided once

  /// rho, h at the current error e2 and its growth Delta = d|e2|/dt.
  Thresholds thresholds(double e2, double delta) const {
    if (p.mode != TriggerMode::aetm) return {p.rho, p.h};
    const double s = delta > 0.0 ? p.epsilon : (delta < 0.0 ? inv_epsilon : 1.0);
    const bool far = std::fabs(e2) > p.Phi;
    return {(far ? p.lambda1 : p.lambda2) * s, (far ? p.lambda3 : p.lambda4) * s};
  }
  /// e2, e2', |e2| - Phi: thresholds() is constant while their signs are (aetm; none otherwise).
  static constexpr std::size_t kSwitches = 3;
  std::array<double, kSwitches> switches(double e2, double e2dot) const { return {e2, e2dot, std::fabs(e2) - p.Phi}; }
  /// varpi of eq. 47.
  double varpi(double e2, double ubar, double rho) const {
    const double z = ipow(e2, 2 * r - 1);
    return -(1.0 + rho) * (ubar * std::tanh(z * ubar / p.kappa) + z / (2.0 * (1.0 - rho) * (1.0 - rho)));
  }
  /// Event condition as a root function: >= 0 fires (|varpi - u| - rho|u| - h).
  static double condition(double varpi, double u, Thresholds th) {
    return std::fabs(varpi - u) - (th.rho * std::fabs(u) + th.h);
  }

  /// What the trigger sees at one instant: the thresholds, varpi and the condition.
  struct Decision {
    Thresholds th;
    double varpi, cond;
  };
  /// The trigger at the last error e (e2 for n = 2, e_n for order n), its derivative e_dot
  /// under the held u, the virtual control u_bar and u: Delta(e) = d|e|/dt, the thresholds of
  /// eqs. 48-49, varpi (eq. 47) and the event condition (>= 0 fires).
  Decision decide(double e, double e_dot, double ubar, double u) const {
    const double delta = e > 0.0 ? e_dot : (e < 0.0 ? -e_dot : 0.0);
    const Thresholds th = thresholds(e, delta);
    const double vp = varpi(e, ubar, th.rho);
    return {th, vp, condition(vp, u, th)};
  }
};

}  // namespace ftaudit::sim
