#pragma once
// Virtual law alpha_1 (eq. 32) and virtual control u_bar (eq. 55), n = 2, with the
// signs reconstructed so that eq. 33 holds with equality and eq. 57 as an inequality:
//   alpha_1 = g1^{-1} ( -k11 Omega1^{(v-1)/2} sig^{r(v-1)+1}(e1) - k12 Omega1^{(w-1)/2} sig^{r(w-1)+1}(e1)
//                       - (2r-1)/(2r) g1 e1 - f1 + x_d' )                         (eq. 32)
//   => V1' = Omega1 g1 e1^{2r-1} e2 - (2r-1)/(2r) Omega1 g1 e1^{2r}
//            - k11 Omega1^{(v+1)/2} |e1|^{r(v+1)} - k12 Omega1^{(w+1)/2} |e1|^{r(w+1)}   (eq. 33)
//   u_bar  = g2^{-1} ( -k21 Omega2^{(v-1)/2} sig^{r(v-1)+1}(e2) - k22 Omega2^{(w-1)/2} sig^{r(w-1)+1}(e2)
//                       - f2 + alpha_1' - 1/(2r) Omega2^{-1} Omega1 g1 e2 - d_hat )  (eq. 55)
// alpha_1' = d/dt alpha_1(x1(t), t) along x1' = f1 + g1 x2 (controller's model) is
// computed exactly by forward-mode AD (src/core/dual.hpp).
// The finite-time design (Design::finite_time) drops the w-terms (k12 = k22 = 0).
#include <cstddef>

#include "src/control/barrier.hpp"
#include "src/control/sigpow.hpp"
#include "src/core/dual.hpp"
#include "src/model/params.hpp"
#include "src/model/plant.hpp"

namespace ftaudit::sim {

struct VirtualLaw {
  static constexpr std::size_t kN = 2;  // the order of the plant these laws serve
  Plant model;
  Reference ref;
  Barrier b1, b2;
  double k11 = 5, k12 = 7, k21 = 4, k22 = 4, v = 0.7, w = 2;
  int r = 1;
  double young_sign = -1.0;  // -1: the reconstruction; +1: mutated twin
  double cross_sign = -1.0;  // -1: the reconstruction; +1: mutated twin
  // (2r-1)/(2r) and 1/(2r), computed once by from() (the same divisions as in the formulas)
  double young_c = 0.5, inv_2r = 0.5;

  /// The barrier of step k + 1 (k = 0: e1, k = 1: e2).
  const Barrier& barrier(std::size_t k) const { return k == 0 ? b1 : b2; }

  /// The laws of the controller's model plant with reference, barriers and gains.
  static VirtualLaw from(const Plant& model, const ReferenceParams& ref, const BarrierParams& b,
                         const ControlParams& c) {
    VirtualLaw L;
    L.model = model;
    L.ref = Reference{ref.amplitude, ref.omega};
    L.r = c.r;
    L.young_c = (2.0 * L.r - 1.0) / (2.0 * L.r);
    L.inv_2r = 1.0 / (2.0 * L.r);
    L.b1 = Barrier{b.ka1, b.kb1, c.r};
    L.b2 = Barrier{b.ka2, b.kb2, c.r};
    L.k11 = c.k11;
    L.k21 = c.k21;
    const bool ft = c.design == Design::finite_time;
    L.k12 = ft ? 0.0 : c.k12;
    L.k22 = ft ? 0.0 : c.k22;
    L.v = c.v;
    L.w = c.w;
    return L;
  }

  /// The stabilising part k1 Omega^{(v-1)/2} sig^{r(v-1)+1}(e) + k2 Omega^{(w-1)/2} sig^{r(w-1)+1}(e).
  /// For e != 0 each term is evaluated as k e m^{p-1} with m = Omega^{1/2} |e|^r > 0, which is
  /// the same number (Omega^{(p-1)/2} |e|^{r(p-1)} e) with one power instead of two; at
  /// e = 0 the sig-power form gives the value 0 and the one-sided derivative rule of sigpow.
  template <class T>
  T power_terms(const T& Om, const T& e, double ka, double kb) const {
    const double rd = static_cast<double>(r);
    if (value(e) == 0.0)
      return T(ka) * ppow(Om, (v - 1.0) / 2.0) * sigpow(e, rd * (v - 1.0) + 1.0) +
             T(kb) * ppow(Om, (w - 1.0) / 2.0) * sigpow(e, rd * (w - 1.0) + 1.0);
    const T m = ppow(Om, 0.5) * ipow(value(e) > 0.0 ? e : -e, r);
    return (T(ka) * ppow(m, v - 1.0) + T(kb) * ppow(m, w - 1.0)) * e;
  }

  template <class T>
  T alpha1(const T& x1, const T& t) const {
    return alpha1_at(x1, ref.xd(t), ref.xd_dot(t), model.f1(x1), model.g1(x1));
  }
  /// alpha_1 from x1, x_d, x_d', f1(x1), g1(x1) (eval() reuses them).
  template <class T>
  T alpha1_at(const T& x1, const T& xd, const T& xd_dot, const T& f1, const T& g1) const {
    const T e1 = x1 - xd;
    const T Om = b1.Omega(e1);
    const T N = -power_terms(Om, e1, k11, k12) + T(young_sign * young_c) * g1 * e1 - f1 + xd_dot;
    return N / g1;
  }

  struct Eval {
    double e1, e2, Omega1, Omega2, alpha1, alpha1_dot, ubar, g1, g2, f1, f2, xd, xd_dot;
  };

  /// Everything the controller computes from measured x1, x2, d_hat at time t.
  Eval eval(double t, double x1, double x2, double dhat) const {
    return eval(x1, x2, dhat, sin_cos(ref.omega * t), sin_cos(x1), sin_cos(x2));
  }
  /// The same from the sines and cosines of omega t, x1 and x2 (TrigPoint).
  Eval eval(double x1, double x2, double dhat, SinCos qt, SinCos q1, SinCos q2) const {
    Eval E{};
    // One forward-mode pass; the value parts are the plain-double evaluations. x_d, x_d',
    // f1, g1 and f2, g2 come from one sine-cosine pair each (Reference::jet, Plant::at_x1/2:
    // the same numbers as the Dual evaluations of xd(t), f1(x1), ... would give).
    const Reference::Jet J = ref.jet(qt);
    const Dual xdD = J.xd, xddD = J.xd_dot;
    // f1, g1 and their x1-derivatives, the tangents then scaled by x1'.
    const Plant::AtX1 P1 = model.at_x1(q1);
    E.f1 = P1.f1;
    E.g1 = P1.g1;
    const double x1dot = E.f1 + E.g1 * x2;
    const Dual x1D(x1, x1dot);
    const Dual a = alpha1_at(x1D, xdD, xddD, Dual(P1.f1, P1.df1 * x1dot), Dual(P1.g1, P1.dg1 * x1dot));
    E.alpha1 = a.v;
    E.alpha1_dot = a.d;
    E.xd = xdD.v;
    E.xd_dot = xddD.v;
    E.e1 = x1 - E.xd;
    E.e2 = x2 - E.alpha1;
    E.Omega1 = b1.Omega(E.e1);
    E.Omega2 = b2.Omega(E.e2);
    const Plant::AtX2 P2 = model.at_x2(x2, q1, q2);
    E.f2 = P2.f2;
    E.g2 = P2.g2;
    const double N = -power_terms(E.Omega2, E.e2, k21, k22) - E.f2 + E.alpha1_dot +
                     cross_sign * inv_2r * E.Omega1 * E.g1 * E.e2 / E.Omega2 - dhat;
    E.ubar = N / E.g2;
    return E;
  }

  /// Right-hand side of eq. 33 at (e1, e2) (the paper's expression, never mutated).
  double eq33(const Eval& E) const {
    const double rd = static_cast<double>(r);
    return E.Omega1 * E.g1 * ipow(E.e1, 2 * r - 1) * E.e2 -
           (2.0 * rd - 1.0) / (2.0 * rd) * E.Omega1 * E.g1 * ipow(E.e1, 2 * r) -
           k11 * ppow(E.Omega1, (v + 1.0) / 2.0) * abspow(E.e1, rd * (v + 1.0)) -
           k12 * ppow(E.Omega1, (w + 1.0) / 2.0) * abspow(E.e1, rd * (w + 1.0));
  }
  /// -sum_i k_i1 Omega_i^{(v+1)/2}|e_i|^{r(v+1)} - sum_i k_i2 Omega_i^{(w+1)/2}|e_i|^{r(w+1)}
  /// (the decay terms of eq. 57), each as k M^{p+1} with M = (Omega |e|^{2r})^{1/2}: one pow
  /// per exponent and error instead of two. Not shared with power_terms (whose exponents
  /// are p - 1): the checks that use this do not reuse the law they check.
  double decay_terms(const Eval& E) const {
    auto term = [&](double Om, double e, double ka, double kb) {
      const double M = std::sqrt(Om * ipow(e * e, r));
      return ka * ppow(M, v + 1.0) + kb * ppow(M, w + 1.0);
    };
    return -term(E.Omega1, E.e1, k11, k12) - term(E.Omega2, E.e2, k21, k22);
  }
};

}  // namespace ftaudit::sim
