#pragma once
// Fixed-time extended state observer (the fteso baseline of Section 4.1, docs/baselines.md) of
// the last state x_2 and the lumped disturbance d of eq. 1, from measured x_2 and the applied u
// only (Menard, Moulay and Perruquetti, "Fixed-time observer with simple gains for uncertain
// systems", Automatica 81, 2017; the bi-homogeneous form of Andrieu, Praly and Astolfi,
// SIAM J. Control Optim. 47(4), 2008):
//   eps = x_2 - z_1
//   z_1' = f_2 + g_2 u + z_2 + k_1 ( sig^{alpha_1}(eps) + sig^{gamma_1}(eps) )
//   z_2' = z_3           + k_2 ( sig^{alpha_2}(eps) + sig^{gamma_2}(eps) )
//   z_3' =                 k_3 ( sig^{alpha_3}(eps) + sig^{gamma_3}(eps) )
//   alpha_i = i alpha - (i - 1),  gamma_i = i gamma - (i - 1),  alpha in (2/3, 1), gamma in (1, 4/3)
// with k = (3 omega, 3 omega^2, omega^3) (the polynomial (s + omega)^3) and d_hat = z_2, so that
// z_3 estimates d'. The estimation errors (eps, d - z_2, d' - z_3) obey
//   eps' = (d - z_2) - k_1 phi_1(eps),  (d - z_2)' = (d' - z_3) - k_2 phi_2(eps),
//   (d' - z_3)' = d'' - k_3 phi_3(eps),
// independent of u and of the plant's other states: homogeneous of negative degree near 0 and
// of positive degree far away, hence convergent (to a neighbourhood set by |d''|) in a time
// bounded independently of the initial error. f_2, g_2 are the controller's model.
#include <array>

#include "src/control/sigpow.hpp"
#include "src/model/params.hpp"

namespace ftaudit::sim {

struct FixedTimeEso {
  static constexpr int kStates = 3;
  std::array<double, kStates> k{}, alpha{}, gamma{};

  static FixedTimeEso from(const BaselineParams& p) {
    FixedTimeEso o;
    const double w = p.eso_omega;
    o.k = {3.0 * w, 3.0 * w * w, w * w * w};
    for (int i = 1; i <= kStates; ++i) {
      o.alpha[static_cast<std::size_t>(i - 1)] = i * p.eso_alpha - (i - 1);
      o.gamma[static_cast<std::size_t>(i - 1)] = i * p.eso_gamma - (i - 1);
    }
    return o;
  }
  /// z' from z, measured x_2, the model's f_2, g_2 and the applied u.
  template <class T>
  void rhs(const T* z, const T& x2, const T& f2, const T& g2, const T& u, T* dz) const {
    const T eps = x2 - z[0];
    auto phi = [&](std::size_t i) { return sigpow(eps, alpha[i]) + sigpow(eps, gamma[i]); };
    dz[0] = f2 + g2 * u + z[1] + k[0] * phi(0);
    dz[1] = z[2] + k[1] * phi(1);
    dz[2] = k[2] * phi(2);
  }
  /// z(0) = (x_2(0), d_hat(0), 0).
  static void init(double x2, double dhat0, double* z) {
    z[0] = x2;
    z[1] = dhat0;
    z[2] = 0.0;
  }
};

}  // namespace ftaudit::sim
