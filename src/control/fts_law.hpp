#pragma once
// Finite-time backstepping (the fts baseline of Section 4.1, docs/baselines.md): the same
// barrier (eqs. 28-31) and backstepping structure with a single fractional power and no
// fixed-time (w > 1) term, no disturbance observer (d_hat = 0), u = u_bar at every Ts:
//   alpha_1 = g_1^{-1} ( -k_11 Omega_1^{(v-1)/2} sig^{r(v-1)+1}(e_1) - (2r-1)/(2r) g_1 e_1 - f_1 + x_d' )
//   u       = g_2^{-1} ( -k_21 Omega_2^{(v-1)/2} sig^{r(v-1)+1}(e_2) - f_2 + alpha_1'
//                        - 1/(2r) Omega_2^{-1} Omega_1 g_1 e_2 )
// With r = 1 the power terms are k Omega^{(v-1)/2} sig^v(e): the sig^gamma law (gamma = v in
// (1/2, 1)) of finite-time backstepping (Huang, Lin and Yang, Automatica 41(5), 2005; with a
// barrier, e.g. Tee, Ge and Tay, Automatica 45(4), 2009 for the BLF). With d = 0 and u = u_bar
// applied continuously, eq. 33 and its step-2 analogue give
//   V' <= -sum_i k_i1 (Omega_i e_i^{2r})^{(v+1)/2} <= -c V^a,  a = (v+1)/2,  c = min(k_11, k_21) (2r)^a
// (ln(k^{2r}/(k^{2r} - e^{2r})) <= Omega e^{2r}, and x^a + y^a >= (x+y)^a for a < 1), so V reaches 0
// by T = V(0)^{1-a} / (c (1 - a)) (Bhat and Bernstein, SIAM J. Control Optim. 38(3), 2000): a
// settling time that grows with the initial error. These are exactly the laws of the existing
// finite-time design (VirtualLaw with k_12 = k_22 = 0); fts differs from it by having no
// observer and no event trigger. The gains and v are control.k11, control.k21, control.v.
#include "src/control/virtual_law.hpp"

namespace ftaudit::sim {

/// The fts laws: VirtualLaw of the finite-time design.
inline VirtualLaw make_fts_law(const Plant& model, const ReferenceParams& ref, const BarrierParams& b,
                               ControlParams c) {
  c.design = Design::finite_time;
  return VirtualLaw::from(model, ref, b, c);
}

/// The promise of the fts laws: V(t)^{1-a} <= V(0)^{1-a} - c (1 - a) t while V > 0 (Bhat and
/// Bernstein's comparison), with a and c as above.
struct FtsPromise {
  double a, c;
  static FtsPromise of(const ControlParams& c) {
    const double a = (c.v + 1.0) / 2.0;
    const double k = c.k11 < c.k21 ? c.k11 : c.k21;
    return {a, k * std::pow(2.0 * c.r, a)};
  }
  /// The bound on V(t)^{1-a}.
  double bound(double V0, double t) const { return std::pow(V0, 1.0 - a) - c * (1.0 - a) * t; }
  double settling_bound(double V0) const { return std::pow(V0, 1.0 - a) / (c * (1.0 - a)); }
};

}  // namespace ftaudit::sim
