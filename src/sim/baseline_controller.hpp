#pragma once
// The controller of a comparison baseline (control.design = rbfnn | fts | fteso;
// docs/baselines.md), dispatched on the design: its closed-loop states xi (rbfnn: the surface
// filter and the RBF weights, src/control/rbfnn.hpp; fteso: the observer z_1..z_3,
// src/control/fteso.hpp; fts: none), their derivatives, and the quantities the loop needs at one
// instant: errors, barriers, u_bar, d_hat and e_2' (for the trigger of fteso).
// fts and fteso use the proposed laws' closed form (src/control/virtual_law.hpp): fts with the
// finite-time design and d_hat = 0 (src/control/fts_law.hpp), fteso with the fixed-time design and
// d_hat = z_2.
#include <cstddef>

#include "src/control/fteso.hpp"
#include "src/control/fts_law.hpp"
#include "src/control/rbfnn.hpp"
#include "src/control/virtual_law.hpp"

namespace ftaudit::sim {

struct BaselineController {
  Design design = Design::fts;
  VirtualLaw law;  // fts (finite-time) and fteso (fixed-time)
  RbfnnLaw nn;     // rbfnn
  FixedTimeEso eso;

  struct Eval {
    double xd, e1, e2, margin1, margin2, V, ubar, dhat, e2_dot, f2, g2;
    double norm_S1 = 0.0, norm_S2 = 0.0, s1 = 0.0, s2 = 0.0;  // rbfnn: |S_i|, s_i (weight bound)
  };

  std::size_t states() const {
    if (design == Design::rbfnn) return nn.states();
    if (design == Design::fteso) return FixedTimeEso::kStates;
    return 0;
  }
  void init(double x1, double x2, double dhat0, double* xi) const {
    if (design == Design::rbfnn) nn.init(x1, x2, xi);
    if (design == Design::fteso) FixedTimeEso::init(x2, dhat0, xi);
  }
  /// At (t, x1, x2, xi) under the held u; dxi (states(), may be null) receives xi'.
  Eval eval(double t, double x1, double x2, const double* xi, double u, double* dxi) const {
    Eval E{};
    if (design == Design::rbfnn) {
      const RbfnnLaw::Eval N = nn.eval(t, x1, x2, xi, dxi);
      E.xd = N.xd, E.e1 = N.e1, E.e2 = N.e2, E.ubar = N.ubar;
      E.margin1 = nn.b1.margin(N.e1), E.margin2 = nn.b2.margin(N.e2);
      E.V = nn.b1.V(N.e1) + nn.b2.V(N.e2);
      E.norm_S1 = N.norm_S1, E.norm_S2 = N.norm_S2, E.s1 = N.s1, E.s2 = N.s2;
      E.f2 = nn.model.f2(x1, x2), E.g2 = nn.model.g2(x1, x2);
      E.e2_dot = E.f2 + E.g2 * u - N.abar1_dot;
      return E;
    }
    const double dhat = design == Design::fteso ? xi[1] : 0.0;
    const VirtualLaw::Eval L = law.eval(t, x1, x2, dhat);
    E.xd = L.xd, E.e1 = L.e1, E.e2 = L.e2, E.ubar = L.ubar, E.dhat = dhat, E.f2 = L.f2, E.g2 = L.g2;
    E.margin1 = law.b1.margin(L.e1), E.margin2 = law.b2.margin(L.e2);
    E.V = law.b1.V(L.e1) + law.b2.V(L.e2);
    E.e2_dot = L.f2 + L.g2 * u + dhat - L.alpha1_dot;
    if (design == Design::fteso && dxi) eso.rhs(xi, x2, L.f2, L.g2, u, dxi);
    return E;
  }
  /// fts and rbfnn apply u_bar at every sample; fteso goes through the trigger (eq. 47).
  bool time_triggered() const { return design != Design::fteso; }
};

}  // namespace ftaudit::sim
