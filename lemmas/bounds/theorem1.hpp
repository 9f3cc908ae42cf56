#pragma once
// Theorem 1 of Zhang et al. (Actuators 2025, 14, 231), eqs. (19)-(25): the
// fixed-time disturbance observer (18), d^' = k_d (c1 sig^iota(dt) + c2 sig^vs(dt)),
// dt = d - d^, 0 < iota < 1 < vs, and the Lyapunov function V_d = dt^2/2 (19).
//
// Derivation (docs/bounds.md, section "Theorem 1"):
//   V_d' = dt d' - k_d c1 |dt|^(iota+1) - k_d c2 |dt|^(vs+1)            (20)-(22)
//        <= |dt| D1 - k_d c1 |dt|^(iota+1) - k_d c2 |dt|^(vs+1),  D1 = sup|d'|
//   and |dt|^(p+1) = (2 V_d)^((p+1)/2), so with alpha = (iota+1)/2, beta = (vs+1)/2
//   the gains are 2^alpha k_d c1 and 2^beta k_d c2.
//   The |dt| D1 term is unbounded, so no constant vt absorbs it while the full
//   gains are kept (the paper's last line of (23) does exactly that). Sound form:
//   spend a fraction eps in (0,1) of each gain on it; by Lemma 2 (Young) with
//   exponent a and K = eps k_d c,
//     D1 s - K s^a <= Y(a, K) := ((a-1)/a) D1 (D1/(a K))^(1/(a-1))   (s >= 0),
//   so V_d' <= -g1 V_d^alpha - g2 V_d^beta + vt with
//     g1 = (1-eps) 2^alpha k_d c1,  g2 = (1-eps) 2^beta k_d c2,
//     vt = min{ Y(iota+1, eps k_d c1), Y(vs+1, eps k_d c2) }.
//   Lemma 1(b) then gives T1 and the residual set {V_d <= V*}, |dt| <= sqrt(2 V*).
// Printed forms (eq. 24, eq. 25), kept literally:
//   T1 <= 2^((1-iota)/2)/(k_d c1 th (1-iota)) + 2^((1-vs)/2)/(k_d c1 th (vs-1))
//        (c1 in the second term: erratum, c2 is what Lemma 1 gives),
//   V* = min{(vt/(2^alpha k_d c1 (1-th)))^(1/alpha), (vt/(2^beta k_d c2 (1-th)))^(1/beta)}
//        with vt undefined in the paper (evaluated here at the corrected vt).
#include "lemmas/bounds/lemma1.hpp"
#include "lemmas/bounds/scalar_ops.hpp"

namespace ftaudit::lemmas::bounds {

enum class Form { printed, corrected };

template <class T>
struct ObserverParams {
  T kd, c1, c2;      // observer gains, eq. (18)
  T iota, varsigma;  // exponents, 0 < iota < 1 < varsigma
  T D1;              // sup |d'(t)|, Assumption 2 (lemmas/bounds/disturbance_rate.hpp)
  T eps;             // fraction of each gain spent on the |dt| D1 term (corrected form)
};

/// Y(a, K) = max_{s>=0} (D1 s - K s^a) = ((a-1)/a) D1 (D1/(a K))^(1/(a-1)), a > 1 (Lemma 2).
template <class T>
T young_residual(const T& D1, const T& a, const T& K) {
  using O = ScalarOps<T>;
  const T one(1);
  return (a - one) / a * D1 * O::pow(D1 / (a * K), one / (a - one));
}

/// The corrected observer's residual constant vt (see the header comment).
template <class T>
T theorem1_vartheta(const ObserverParams<T>& p) {
  using O = ScalarOps<T>;
  const T one(1);
  return O::min(young_residual(p.D1, p.iota + one, p.eps * p.kd * p.c1),
                young_residual(p.D1, p.varsigma + one, p.eps * p.kd * p.c2));
}

/// Lemma 1 constants of V_d' <= -g1 V_d^alpha - g2 V_d^beta (+ vt).
/// printed: the gains of eq. (23)'s last line (2^alpha k_d c1, 2^beta k_d c2);
/// corrected: the same times (1 - eps).
template <class T>
Lemma1Constants<T> theorem1_constants(const ObserverParams<T>& p, Form f) {
  using O = ScalarOps<T>;
  const T one(1), two(2);
  const T alpha = (p.iota + one) / two;
  const T beta = (p.varsigma + one) / two;
  const T scale = f == Form::corrected ? one - p.eps : one;
  return {scale * O::pow(two, alpha) * p.kd * p.c1, scale * O::pow(two, beta) * p.kd * p.c2, alpha, beta};
}

/// T1: eq. (24) as printed, or Lemma 1(b) applied to the corrected constants.
template <class T>
T theorem1_T1(const ObserverParams<T>& p, const T& theta, Form f) {
  using O = ScalarOps<T>;
  const T one(1), two(2);
  if (f == Form::printed) {
    return O::pow(two, (one - p.iota) / two) / (p.kd * p.c1 * theta * (one - p.iota)) +
           O::pow(two, (one - p.varsigma) / two) / (p.kd * p.c1 * theta * (p.varsigma - one));
  }
  return lemma1_practical_T(theorem1_constants(p, Form::corrected), theta);
}

/// Level V* of the observer's residual set {V_d <= V*}: eq. (25) as printed (its
/// vt taken as the corrected one) or Lemma 1(b) with the corrected constants.
template <class T>
T theorem1_residual_level(const ObserverParams<T>& p, const T& theta, Form f) {
  return lemma1_residual_level(theorem1_constants(p, f), theorem1_vartheta(p), theta);
}

/// Bound on |dt| on the residual set: |dt| <= sqrt(2 V*).
template <class T>
T theorem1_error_bound(const ObserverParams<T>& p, const T& theta, Form f) {
  using O = ScalarOps<T>;
  return O::sqrt(T(2) * theorem1_residual_level(p, theta, f));
}

}  // namespace ftaudit::lemmas::bounds
