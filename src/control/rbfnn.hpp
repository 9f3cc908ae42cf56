#pragma once
// Adaptive RBF neural-network backstepping (the rbfnn baseline of Section 4.1, docs/baselines.md)
// for the strict-feedback plant of eq. 1 (n = 2) with the same barrier functions (eqs. 28-31):
// Gaussian RBF networks W_i^T S_i(Z_i) approximate the unknown f_1 and f_2 + d (Ge and Wang,
// IEEE Trans. Neural Netw. 13(1), 2002; Tee, Ge and Tay, Automatica 45(4), 2009, for the
// barrier), the weights are updated with sigma-modification (Ioannou and Sun, Robust Adaptive
// Control, 1996, Sec. 8.4.1) and alpha_1' is taken from a first-order surface filter (dynamic
// surface control, Wang and Huang, IEEE Trans. Neural Netw. 16(1), 2005):
//   e_1 = x_1 - x_d,  s_1 = Omega_1 e_1^{2r-1}                     (BLF gradient, eqs. 28-31)
//   alpha_1 = g_1^{-1} ( -c_1 e_1 - (2r-1)/(2r) g_1 e_1 - W_1^T S_1(x_1) + x_d' )
//   tau abar_1' = alpha_1 - abar_1,   abar_1(0) = alpha_1(0)       (surface filter)
//   e_2 = x_2 - abar_1,  s_2 = Omega_2 e_2^{2r-1}
//   u = g_2^{-1} ( -c_2 e_2 - W_2^T S_2(x_1, x_2) + abar_1' - 1/(2r) Omega_2^{-1} Omega_1 g_1 e_2 )
//   W_i' = Gamma ( S_i s_i - sigma W_i ),  W_i(0) = 0              (sigma-modification)
// S_j(Z) = exp(-sum_k (Z_k - mu_jk)^2 / b_k^2): nodes on a uniform grid of `nodes` points per
// input over x_1 in [-2, 2] and x_2 in [-4, 4] (widths b_k = the grid spacing). g_1, g_2 are the
// controller's model, as for the proposed laws. The weights and abar_1 are states of the closed
// loop (src/sim/baseline_controller.hpp). Sigma-modification bounds the weights: with
// |W_i|' <= Gamma (|S_i| |s_i| - sigma |W_i|), |W_i(t)| <= max(|W_i(0)|, sup |S_i| |s_i| / sigma).
#include <cmath>
#include <cstddef>
#include <vector>

#include "src/control/barrier.hpp"
#include "src/model/params.hpp"
#include "src/model/plant.hpp"

namespace ftaudit::sim {

/// A Gaussian RBF network over a uniform grid of nodes^dim centres.
struct RbfGrid {
  int dim = 1, nodes = 7;
  double lo[2] = {-2.0, -4.0}, hi[2] = {2.0, 4.0};
  std::size_t size() const {
    return dim == 1 ? static_cast<std::size_t>(nodes) : static_cast<std::size_t>(nodes * nodes);
  }
  double centre(int k, int j) const { return lo[k] + (hi[k] - lo[k]) * j / (nodes - 1); }
  double width(int k) const { return (hi[k] - lo[k]) / (nodes - 1); }
  /// S(Z) into out (size()), Z = (z0) or (z0, z1) by dim.
  template <class T>
  void basis(const T& z0, const T& z1, T* out) const {
    using std::exp;
    if (dim == 1) {
      for (int j = 0; j < nodes; ++j) {
        const T q = (z0 - centre(0, j)) / width(0);
        out[j] = exp(-q * q);
      }
      return;
    }
    for (int a = 0; a < nodes; ++a)
      for (int c = 0; c < nodes; ++c) {
        const T q0 = (z0 - centre(0, a)) / width(0), q1 = (z1 - centre(1, c)) / width(1);
        out[a * nodes + c] = exp(-(q0 * q0 + q1 * q1));
      }
  }
};

struct RbfnnLaw {
  Plant model;
  Reference ref;
  Barrier b1, b2;
  BaselineParams p;
  RbfGrid net1{1}, net2{2};
  int r = 1;
  double adapt_sign = 1.0;  // +1: the design; -1: the mutated twin (flipped adaptive law)

  static RbfnnLaw from(const Plant& model, const ReferenceParams& ref, const BarrierParams& b, const ControlParams& c,
                       const BaselineParams& p) {
    RbfnnLaw L;
    L.model = model;
    L.ref = Reference{ref.amplitude, ref.omega};
    L.b1 = Barrier{b.ka1, b.kb1, c.r};
    L.b2 = Barrier{b.ka2, b.kb2, c.r};
    L.p = p;
    L.r = c.r;
    L.net1.nodes = L.net2.nodes = p.nn_nodes;
    return L;
  }
  /// Closed-loop states of the controller: abar_1, W_1 (net1.size()), W_2 (net2.size()).
  std::size_t states() const { return 1 + net1.size() + net2.size(); }

  struct Eval {
    double xd, e1, e2, s1, s2, Omega1, Omega2, alpha1, abar1_dot, ubar, norm_S1, norm_S2;
  };
  /// The laws at (t, x1, x2) with controller states xi; dxi (states()) receives xi'.
  Eval eval(double t, double x1, double x2, const double* xi, double* dxi) const {
    const double yc = (2.0 * r - 1.0) / (2.0 * r), inv_2r = 1.0 / (2.0 * r);
    const std::size_t n1 = net1.size(), n2 = net2.size();
    const double* W1 = xi + 1;
    const double* W2 = W1 + n1;
    std::vector<double> S(n1 + n2);
    net1.basis(x1, x2, S.data());
    net2.basis(x1, x2, S.data() + n1);
    double f1hat = 0.0, f2hat = 0.0, nS1 = 0.0, nS2 = 0.0;
    for (std::size_t j = 0; j < n1; ++j) f1hat += W1[j] * S[j], nS1 += S[j] * S[j];
    for (std::size_t j = 0; j < n2; ++j) f2hat += W2[j] * S[n1 + j], nS2 += S[n1 + j] * S[n1 + j];
    Eval E{};
    E.xd = ref.xd(t);
    E.e1 = x1 - E.xd;
    const double g1 = model.g1(x1);
    E.Omega1 = b1.Omega(E.e1);
    E.s1 = E.Omega1 * ipow(E.e1, 2 * r - 1);
    E.alpha1 = (-p.nn_c1 * E.e1 - yc * g1 * E.e1 - f1hat + ref.xd_dot(t)) / g1;
    const double abar1 = xi[0];
    E.abar1_dot = (E.alpha1 - abar1) / p.nn_tau;
    E.e2 = x2 - abar1;
    E.Omega2 = b2.Omega(E.e2);
    E.s2 = E.Omega2 * ipow(E.e2, 2 * r - 1);
    const double g2 = model.g2(x1, x2);
    E.ubar = (-p.nn_c2 * E.e2 - f2hat + E.abar1_dot - inv_2r * E.Omega1 * g1 * E.e2 / E.Omega2) / g2;
    E.norm_S1 = std::sqrt(nS1);
    E.norm_S2 = std::sqrt(nS2);
    if (dxi) {
      dxi[0] = E.abar1_dot;
      for (std::size_t j = 0; j < n1; ++j) dxi[1 + j] = p.nn_gamma * (adapt_sign * S[j] * E.s1 - p.nn_sigma * W1[j]);
      for (std::size_t j = 0; j < n2; ++j)
        dxi[1 + n1 + j] = p.nn_gamma * (adapt_sign * S[n1 + j] * E.s2 - p.nn_sigma * W2[j]);
    }
    return E;
  }
  /// abar_1(0) = alpha_1(0) with zero weights.
  void init(double x1, double x2, double* xi) const {
    for (std::size_t j = 0; j < states(); ++j) xi[j] = 0.0;
    xi[0] = x2;  // any value: replaced by alpha_1(0) below
    xi[0] = eval(0.0, x1, x2, xi, nullptr).alpha1;
  }
};

}  // namespace ftaudit::sim
