#pragma once
// Lemma 1 of Zhang et al. (Actuators 2025, 14, 231), eqs. (3)-(7): fixed-time
// settling-time bounds, as templates over the number type (ScalarOps<T>).
// (Equation numbers reconstructed from the extracted text: (17) and (18) are
// the observer error and law, so Lemma 1 occupies (3)-(7).)
//
// (a) V' <= -g1 V^a - g2 V^b, 0 < a < 1 < b, g1, g2 > 0 (eq. 3):
//       T <= T_max = 1/(g1 (1 - a)) + 1/(g2 (b - 1))                      (eq. 4)
//     Proof: while V >= 1, V' <= -g2 V^b, so V reaches 1 within
//     int_1^inf dV/(g2 V^b) = 1/(g2 (b-1)); then V' <= -g1 V^a reaches 0 within
//     int_0^1 dV/(g1 V^a) = 1/(g1 (1-a)). Each exponent pairs with its own gain.
// (b) V' <= -g1 V^a - g2 V^b + vt, vt > 0 (eq. 5), 0 < th < 1: wherever
//     (1-th) g1 V^a >= vt or (1-th) g2 V^b >= vt, V' <= -th g1 V^a - th g2 V^b;
//     that holds for every V > V* with
//       V* = min{ (vt/(g1 (1-th)))^(1/a), (vt/(g2 (1-th)))^(1/b) }       (eq. 7)
//     so V enters (and never leaves) Xi = {V <= V*} within
//       T_max = 1/(g1 th (1-a)) + 1/(g2 th (b-1)).                          (eq. 6)
// Both forms are printed correctly in the paper (docs/bounds.md).
//
// The mutation `swap_exponents` pairs g1 with b and g2 with a (the kind of slip
// found in eq. 68); it exists only so that tests can show a wrong formula gives
// a different enclosure.
#include "lemmas/bounds/scalar_ops.hpp"

namespace ftaudit::lemmas::bounds {

enum class Lemma1Mutation { none, swap_exponents };

template <class T>
struct Lemma1Constants {
  T gamma1, gamma2;  // gains of the V^alpha and V^beta terms
  T alpha, beta;     // 0 < alpha < 1 < beta
};

/// T_max of Lemma 1(a), eq. (4).
template <class T>
T lemma1_T(const Lemma1Constants<T>& c, Lemma1Mutation m = Lemma1Mutation::none) {
  const T one(1);
  if (m == Lemma1Mutation::swap_exponents) {
    return one / (c.gamma1 * (c.beta - one)) + one / (c.gamma2 * (one - c.alpha));
  }
  return one / (c.gamma1 * (one - c.alpha)) + one / (c.gamma2 * (c.beta - one));
}

/// T_max of Lemma 1(b), eq. (6), for 0 < theta < 1.
template <class T>
T lemma1_practical_T(const Lemma1Constants<T>& c, const T& theta, Lemma1Mutation m = Lemma1Mutation::none) {
  const T one(1);
  if (m == Lemma1Mutation::swap_exponents) {
    return one / (c.gamma1 * theta * (c.beta - one)) + one / (c.gamma2 * theta * (one - c.alpha));
  }
  return one / (c.gamma1 * theta * (one - c.alpha)) + one / (c.gamma2 * theta * (c.beta - one));
}

/// Level V* of the residual set Xi = {V <= V*} of Lemma 1(b), eq. (7).
template <class T>
T lemma1_residual_level(const Lemma1Constants<T>& c, const T& vartheta, const T& theta,
                        Lemma1Mutation m = Lemma1Mutation::none) {
  using O = ScalarOps<T>;
  const T one(1);
  const T a = m == Lemma1Mutation::swap_exponents ? c.beta : c.alpha;
  const T b = m == Lemma1Mutation::swap_exponents ? c.alpha : c.beta;
  const T first = O::pow(vartheta / (c.gamma1 * (one - theta)), one / a);
  const T second = O::pow(vartheta / (c.gamma2 * (one - theta)), one / b);
  return O::min(first, second);
}

}  // namespace ftaudit::lemmas::bounds
