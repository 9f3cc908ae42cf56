#pragma once
// Fixed-time disturbance observer (eq. 18), two forms.
//  literal:  d_hat' = kd ( c1 sig^iota(d~) + c2 sig^varsigma(d~) ),  d~ = d - d_hat,
//            0 < iota < 1 < varsigma. Needs the true d (as the paper's simulation must
//            have): V_d = d~^2/2 gives V_d' <= |d~| D1 - kd c1 |d~|^{1+iota} - kd c2 |d~|^{1+varsigma} (eq. 23).
//  implementable: built from measured x2 only, with an auxiliary copy z of x_n's dynamics,
//            sigma = x2 - z,
//              z'     = f2 + g2 u + d_hat + l ( c1 sig^{(1+iota)/2}(sigma) + c2 sig^{(1+varsigma)/2}(sigma) )
//              d_hat' = kd ( c1 sig^iota(sigma) + c2 sig^varsigma(sigma) )
//            so sigma' = d~ - l phi1(sigma), d~' = d' - kd phi2(sigma): the error system of a
//            uniformly convergent (Cruz-Zavala/Moreno/Fridman-type) differentiator; with
//            iota > 0 it converges to a neighbourhood of 0 whose size grows with |d'|.
//            Linearised gains: sigma'' + l(c1+c2) sigma' + kd(c1+c2) sigma = d'.
#include <cmath>

#include "src/control/sigpow.hpp"
#include "src/model/params.hpp"

namespace ftaudit::sim {

struct Observer {
  ObserverParams p;
  double phi2(double s) const { return p.c1 * sigpow(s, p.iota) + p.c2 * sigpow(s, p.varsigma); }
  double phi1(double s) const {
    return p.c1 * sigpow(s, 0.5 * (1.0 + p.iota)) + p.c2 * sigpow(s, 0.5 * (1.0 + p.varsigma));
  }
  /// Derivatives of phi1, phi2 (capped at 1e12 where a power < 1 makes them infinite).
  double dphi2(double s) const {
    const double a = std::fabs(s);
    if (a == 0.0) return 1e12;
    return std::fmin(1e12, p.c1 * p.iota * upow(a, p.iota - 1.0) + p.c2 * p.varsigma * upow(a, p.varsigma - 1.0));
  }
  double dphi1(double s) const {
    const double a = std::fabs(s);
    const double q1 = 0.5 * (1.0 + p.iota), q2 = 0.5 * (1.0 + p.varsigma);
    if (a == 0.0) return 1e12;
    return std::fmin(1e12, p.c1 * q1 * upow(a, q1 - 1.0) + p.c2 * q2 * upow(a, q2 - 1.0));
  }
  /// literal d_hat' from the true d~.
  double dhat_dot_literal(double dtilde) const { return p.kd * phi2(dtilde); }
  /// implementable: (z', d_hat') from sigma = x2 - z and the model's f2 + g2 u.
  void implementable(double sigma, double f2_g2u, double dhat, double& zdot, double& dhatdot) const {
    zdot = f2_g2u + dhat + p.l * phi1(sigma);
    dhatdot = p.kd * phi2(sigma);
  }
};

}  // namespace ftaudit::sim
