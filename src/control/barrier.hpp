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
  template <class T>
  T Omega(const T& e) const {
    const double k2r = std::pow(side(value(e)), 2 * r);
    return T(1.0) / (T(k2r) - ipow(e, 2 * r));
  }
  double V(double e) const {
    const double k2r = std::pow(side(e), 2 * r);
    return std::log(k2r / (k2r - std::pow(e, 2 * r))) / (2.0 * r);
  }
  /// dV/de = Omega(e) e^{2r-1}.
  double dV(double e) const { return Omega(e) * ipow(e, 2 * r - 1); }
};

}  // namespace ftaudit::sim
