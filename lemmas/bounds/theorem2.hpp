#pragma once
// Theorem 2 of Zhang et al. (Actuators 2025, 14, 231), eqs. (59)-(68): settling
// time T and residual set Xi of the backstepping tracking errors e_1..e_n under
// the log barrier Lyapunov function V = sum_j V_(j),
//   V_(j) = (1/2r) ln(k_j^2r / (k_j^2r - e_j^2r)),  k_j = k_bj (e_j > 0), k_aj (e_j <= 0).
//
// Derivation (docs/bounds.md, section "Theorem 2"). With m_j = e_j / k_j (63),
// Omega_j e_j^2r = m_j^2r / (1 - m_j^2r), so (61) reads
//   V' <= -sum k_i1 (m_i^2r/(1-m_i^2r))^((v+1)/2) - sum k_i2 (m_i^2r/(1-m_i^2r))^((w+1)/2) + rho.
// Lemma 4 (ln(1/(1-x)) <= x/(1-x)) gives m^2r/(1-m^2r) >= 2r V_(i); Lemma 3 gives
// sum xi^s >= (sum xi)^s for 0 < s < 1 and sum xi^s >= n^(1-s) (sum xi)^s for s > 1.
// Hence, with A = min k_i1 and B = min k_i2,
//   V' <= -g1 V^((v+1)/2) - g2 V^((w+1)/2) + rho,
//   g1 = A (2r)^((v+1)/2),   g2 = B (2r)^((w+1)/2) n^((1-w)/2),
// and Lemma 1(b) gives T = 2/(g1 th (1-v)) + 2/(g2 th (w-1)) and
//   Xi = {V <= min{(rho/(g1 (1-th)))^(2/(v+1)), (rho/(g2 (1-th)))^(2/(w+1))}}.
// Printed (65)-(68): A = B = min{k_i1}, g1 = A, g2 = B (no (2r)^s, no n^(1-s)),
//   T <= 2/(g2 th (1-v)) + 2/(g1 th (w-1))  (gains swapped against their exponents).
// rho (59): rho >= Omega_n g_n (0.2785 kappa + h^2/2). Omega_n = 1/(k_n^2r - e_n^2r) is
// unbounded on the constraint set |e_n| < k_n, so rho is bounded here over
// |e_n| <= delta k_n (delta = barrier_frac < 1): Omega_n <= 1/(k_n^2r (1 - delta^2r)).
// The corrected rho also keeps the term Omega_n e_n^(2r-1) dt of (57), which the
// paper drops after T1 although dt only reaches Theorem 1's residual set:
//   rho = max over sides k of [g_nM (0.2785 kappa + h^2/2) + (delta k)^(2r-1) dtbar]
//                             / (k^2r (1 - delta^2r)).
#include <stdexcept>
#include <vector>

#include "lemmas/bounds/lemma1.hpp"
#include "lemmas/bounds/scalar_ops.hpp"
#include "lemmas/bounds/theorem1.hpp"
#include "src/core/ipow.hpp"

namespace ftaudit::lemmas::bounds {

// b_from_k1: eq. 65's B = min k_i1 in the corrected form; drop_n_factor: the corrected gamma2
// without Lemma 3's n^((1-w)/2) (the mutated twin of the order-n table).
enum class Theorem2Mutation { none, b_from_k1, drop_n_factor };

template <class T>
struct ControllerParams {
  int n = 2;          // system order
  int r = 1;          // barrier exponent, positive integer
  std::vector<T> k1;  // k_i1, i = 1..n
  std::vector<T> k2;  // k_i2, i = 1..n
  T v, w;             // 0 < v < 1 < w
  T ka_n, kb_n;       // constraint of e_n: -ka_n < e_n < kb_n
  T gn_max;           // g_nM of Assumption 1
  T kappa, h;         // event-trigger constants, eqs. (47)-(53)
  T barrier_frac;     // delta: rho is bounded over |e_n| <= delta k_n
  T dtilde_bound;     // bound on |dt| after T1 (Theorem 1's residual set), corrected rho
};

template <class T>
T min_of(const std::vector<T>& xs) {
  if (xs.empty()) throw std::invalid_argument("min_of: empty gain list");
  T m = xs.front();
  for (const auto& x : xs) m = ScalarOps<T>::min(m, x);
  return m;
}

/// Lemma 1 constants of V' <= -g1 V^alpha - g2 V^beta + rho, alpha = (v+1)/2, beta = (w+1)/2.
template <class T>
Lemma1Constants<T> theorem2_constants(const ControllerParams<T>& p, Form f,
                                      Theorem2Mutation m = Theorem2Mutation::none) {
  using O = ScalarOps<T>;
  const T one(1), two(2);
  const T alpha = (p.v + one) / two;
  const T beta = (p.w + one) / two;
  const T A = min_of(p.k1);
  const T B = (f == Form::printed || m == Theorem2Mutation::b_from_k1) ? min_of(p.k1) : min_of(p.k2);
  if (f == Form::printed) return {A, B, alpha, beta};
  const T two_r(2 * p.r);
  const T nn(p.n);
  const T n_factor = m == Theorem2Mutation::drop_n_factor ? one : O::pow(nn, (one - p.w) / two);
  return {A * O::pow(two_r, alpha), B * O::pow(two_r, beta) * n_factor, alpha, beta};
}

/// rho of eq. (59) bounded over |e_n| <= delta k_n (printed: without the dt term).
template <class T>
T theorem2_rho(const ControllerParams<T>& p, Form f) {
  using O = ScalarOps<T>;
  const T one(1), two(2);
  const T trig = O::decimal("0.2785") * p.kappa + p.h * p.h / two;
  auto side = [&](const T& k) {
    T num = p.gn_max * trig;
    if (f == Form::corrected) num = num + ipow(p.barrier_frac * k, 2 * p.r - 1) * p.dtilde_bound;
    return num / (ipow(k, 2 * p.r) * (one - ipow(p.barrier_frac, 2 * p.r)));
  };
  return O::max(side(p.ka_n), side(p.kb_n));
}

/// T: eq. (68) as printed (gains swapped) or Lemma 1(b) with the corrected constants.
template <class T>
T theorem2_T(const ControllerParams<T>& p, const T& theta, Form f, Theorem2Mutation m = Theorem2Mutation::none) {
  const auto c = theorem2_constants(p, f, m);
  if (f == Form::printed) {
    const T one(1), two(2);
    return two / (c.gamma2 * theta * (one - p.v)) + two / (c.gamma1 * theta * (p.w - one));
  }
  return lemma1_practical_T(c, theta);
}

/// Level V* of Xi = {V <= V*}, eq. (67) (same shape in both forms; constants differ).
template <class T>
T theorem2_residual_level(const ControllerParams<T>& p, const T& theta, Form f,
                          Theorem2Mutation m = Theorem2Mutation::none) {
  return lemma1_residual_level(theorem2_constants(p, f, m), theorem2_rho(p, f), theta);
}

/// On Xi, each V_(j) <= V*, so |e_j| <= k_j (1 - exp(-2r V*))^(1/2r).
template <class T>
T theorem2_error_bound(const T& k, int r, const T& level) {
  using O = ScalarOps<T>;
  const T one(1);
  const T two_r(2 * r);
  return k * O::pow(one - O::exp(-(two_r * level)), one / two_r);
}

}  // namespace ftaudit::lemmas::bounds
