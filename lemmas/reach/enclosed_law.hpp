#pragma once
// The control law of the certified sampled loop (lemmas/reach/certify_loop.hpp), r = 1, on
// S = Interval (its values over a box of the state) or Grad<3> (with their gradients in
// (x1, x2, u), for the loop's mean-value forms); the time derivatives along the flow by
// first-order Taylor series over S (lemmas/reach/taylor.hpp). What these functions enclose, for
// every state in the box and every parameter value in its enclosure (enclosed_plant.hpp):
//   omega    Omega of eq. 31;
//   alpha1   alpha_1 of eq. 32 and, as coefficient 1 of its series, alpha_1' along the model's flow;
//   law_at   e1, e2 (eq. 26), u_bar (eq. 55, n = 2) and e2' under the held u;
//   thresholds  rho, h of eqs. 48-49 over every case the enclosures leave possible (aetm), or the
//            constants (fixed thresholds);
//   varpi    varpi of eq. 47.
// The signs and powers are those of docs/reconstruction.md, as in the simulator
// (src/control/virtual_law.hpp, src/control/trigger.hpp). Where the side of e of the barrier or
// the sign under sig^p is undecided and the formula differs between the sides, they throw
// std::domain_error; omega over an interval value (order 0) takes the hull of both sides.
#include <stdexcept>
#include <type_traits>

#include "lemmas/reach/enclosed_plant.hpp"
#include "lemmas/reach/taylor.hpp"

namespace ftaudit::lemmas::reach::closed_loop {

template <class S>
using TS = Taylor<S>;
using G3 = Grad<3>;

/// a and b the same interval (the same two bounds).
inline bool same(const I& a, const I& b) {
  return a.lower() == b.lower() && a.upper() == b.upper();
}
/// Omega of eq. 31 (r = 1): 1 / (k^2 - e^2) with k = kb for e > 0, ka for e <= 0; where the sign of
/// e is undecided, the common formula if ka = kb, else the hull of both (values only).
template <class S>
TS<S> omega(const TS<S>& e, const I& ka, const I& kb) {
  const TS<S> e2 = e * e;
  const I& ev = coef::val(e[0]);
  auto with = [&](const I& k) { return TS<S>(1.0) / (TS<S>(S(k * k)) - e2); };
  if (ev.lower() > 0.0) return with(kb);
  if (ev.upper() <= 0.0 || same(ka, kb)) return with(ka);
  if constexpr (std::is_same_v<S, I>) {
    if (e.order() == 0) return TS<S>(ia::hull(with(ka)[0], with(kb)[0]));
  }
  throw std::domain_error("Omega: the side of e is undecided");
}
/// alpha_1 of eq. 32 (r = 1) at x1 with x_d, x_d' (series in time: coefficient 1 is alpha_1').
template <class S>
TS<S> alpha1(const Params& P, const TS<S>& x1, const TS<S>& xd, const TS<S>& xd_dot) {
  using T = TS<S>;
  const I one(1.0);
  const T s = P.plant.arm() ? T(0.0) : sin(x1), c = P.plant.arm() ? T(0.0) : cos(x1);
  const T f1 = P.plant.f1<T>(one, s, c), g1 = P.plant.g1<T>(one, s, c);
  const T e1 = x1 - xd;
  const T Om = omega(e1, P.ka1, P.kb1);
  const I half = ia::enclose_ratio(1, 2);
  const T N = -(T(S(P.k11)) * pow(Om, (P.v - I(1.0)) * half) * sig_pow(e1, P.v) +
                T(S(P.k12)) * pow(Om, (P.w - I(1.0)) * half) * sig_pow(e1, P.w)) -
              T(S(half)) * g1 * e1 - f1 + xd_dot;
  return N / g1;
}

/// The controller at a sample over the state (x1, x2) in S, with d_hat and the held u.
template <class S>
struct Law {
  S e1, e2, ubar, e2dot;
};
template <class S>
Law<S> law_at(const Params& P, const I& t, const S& x1, const S& x2, const S& u, const I& dhat) {
  using T = TS<S>;
  const bool arm = P.plant.arm();
  const S sx1 = coef::sin(x1), cx1 = arm ? S(0.0) : coef::cos(x1);
  const S sx2 = arm ? S(0.0) : coef::sin(x2), cx2 = arm ? S(0.0) : coef::cos(x2);
  const I one(1.0);  // the controller's model
  const S f1 = P.plant.f1<S>(one, sx1, cx1), g1 = P.plant.g1<S>(one, sx1, cx1);
  const S f2 = P.plant.f2<S>(one, sx1, x2, sx2, cx2), g2 = P.plant.g2<S>(one, sx2, cx2);
  const T tt = T::variable(1, S(t));
  T x1t = T::constant(1, x1);
  x1t[1] = f1 + g1 * x2;                            // x1' along the model's flow
  const T a = alpha1<S>(P, x1t, sin(tt), cos(tt));  // x_d = sin t (A = omega = 1)
  Law<S> L{x1 - S(ia::sin(t)), x2 - a[0], S(0.0), S(0.0)};
  const T e2(L.e2), Om2 = omega(e2, P.ka2, P.kb2), Om1 = omega(T(L.e1), P.ka1, P.kb1);
  const I half = ia::enclose_ratio(1, 2);
  const T N = -(T(S(P.k21)) * pow(Om2, (P.v - I(1.0)) * half) * sig_pow(e2, P.v) +
                T(S(P.k22)) * pow(Om2, (P.w - I(1.0)) * half) * sig_pow(e2, P.w)) -
              T(f2) + T(a[1]) - T(S(half)) * Om1 * T(g1) * e2 / Om2 - T(S(dhat));
  L.ubar = N[0] / g2;
  L.e2dot = f2 + g2 * u + S(dhat) - a[1];
  return L;
}

/// rho, h of eqs. 48-49 (aetm) over every case the enclosures leave possible; fixed: constants.
struct Thresholds {
  I rho, h;
};
Thresholds thresholds(const Params& P, const Law<I>& L);

/// varpi of eq. 47 (r = 1).
template <class S>
S varpi(const Params& P, const S& e2, const S& ubar, const I& rho) {
  const I one_minus = I(1.0) - rho;
  const S th = coef::tanh(e2 * ubar / S(P.kappa));
  return -S(I(1.0) + rho) * (ubar * th + e2 / S(I(2.0) * one_minus * one_minus));
}

}  // namespace ftaudit::lemmas::reach::closed_loop
