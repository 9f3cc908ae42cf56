#pragma once
// Asymmetric logarithmic barrier Lyapunov function (eqs. 28-31), r a positive integer:
//   q(e) = 1 if e > 0, 0 if e <= 0                                       (eq. 29)
//   V(e) = q/(2r) ln(kb^{2r}/(kb^{2r}-e^{2r})) + (1-q)/(2r) ln(ka^{2r}/(ka^{2r}-e^{2r}))
//   Omega(e) = q/(kb^{2r}-e^{2r}) + (1-q)/(ka^{2r}-e^{2r})                 (eq. 31)
// so that dV/de = Omega(e) e^{2r-1} (continuous at 0 since e^{2r-1} -> 0 there) and
// V_1' = Omega_1 e_1^{2r-1} (f1 + g1 x2 - x_d')                           (eq. 30).
// Defined for -ka < e < kb; outside, V = +inf is signalled by Omega <= 0.
#include <cmath>

#include "src/control/sigpow.hpp"

namespace ftaudit::sim {

struct Barrier {
  double ka = 1.0, kb = 1.0;
  int r = 1;
  /// Bound on the side of e: kb for e > 0, ka for e <= 0 (q(e) of eq. 29).
  double side(double e) const { return e > 0.0 ? kb : ka; }
  bool inside(double e) const { return e > -ka && e < kb; }
  /// Distance to the barrier (> 0 inside).
  double margin(double e) const { return std::fmin(kb - e, e + ka); }
  /// k^{2r} of the side of e, by 2r - 1 products (std::pow(k, 2r) costs a full pow call,
  /// and this is on the hot path: three Omega per evaluation of the control law).
  double k2r(double e) const { return ipow(side(e), 2 * r); }
  template <class T>
  T Omega(const T& e) const {
    return T(1.0) / (T(k2r(value(e))) - ipow(e, 2 * r));
  }
  double V(double e) const {
    const double k = k2r(e);
    return std::log(k / (k - ipow(e, 2 * r))) / (2.0 * r);
  }
  /// dV/de = Omega(e) e^{2r-1}.
  double dV(double e) const { return Omega(e) * ipow(e, 2 * r - 1); }
};

}  // namespace ftaudit::sim
