#pragma once
// Taylor coefficients of the solution of x' = f(t, x) through (t0, x0), in a coefficient ring C
// (lemmas/reach/coefficients.hpp), by the classical recursion of automatic Taylor integration
// (Moore 1966; Nedialkov, Jackson & Corliss 1999, sec. 3): with x(t0 + s) = sum_k x_k s^k,
//   x_{k+1} = f(t0 + s, x(t0 + s))_k / (k + 1),
// each f_k computed by interval Taylor arithmetic (lemmas/reach/taylor.hpp) from x_0..x_k.
// Over a box of (t0, x0) every x_k encloses the k-th coefficient of every solution through the
// box (inclusion property). With C = Grad<N> seeded with the identity at x0, the gradients are
// the Taylor coefficients of the variational equation V' = D_x f V, V(t0) = I.
//
// The right-hand side F is the caller's templated code, called as
//   std::array<T, N> F::operator()(const T& t, const std::array<T, N>& x) const
// with T = Taylor<C>; the same template is what double-precision code instantiates on double.
#include <array>
#include <vector>

#include "lemmas/reach/literal.hpp"
#include "lemmas/reach/taylor.hpp"

namespace ftaudit::lemmas::reach {

template <int N>
using IVec = std::array<Interval, N>;

/// x_0..x_p of the solution through (t0, x0): p + 1 vectors.
template <class C, int N, class F>
std::vector<std::array<C, N>> solution_coefficients(const F& f, const C& t0, const std::array<C, N>& x0, int p) {
  std::vector<std::array<C, N>> out(static_cast<std::size_t>(p + 1));
  out[0] = x0;
  std::array<Taylor<C>, N> x;
  for (int i = 0; i < N; ++i) x[i] = Taylor<C>(x0[i]);
  for (int k = 0; k < p; ++k) {
    const Taylor<C> t = Taylor<C>::variable(k, t0);
    const std::array<Taylor<C>, N> dx = f(t, x);
    const C inv = C(coef::inverse(k + 1));
    std::array<Taylor<C>, N> next;
    for (int i = 0; i < N; ++i) {
      next[i] = Taylor<C>::constant(k + 1, C(0.0));
      for (int j = 0; j <= k; ++j) next[i][j] = x[i].order() >= j ? x[i][j] : C(0.0);
      const C xk1 = (dx[i].order() >= k ? dx[i][k] : C(0.0)) * inv;
      next[i][k + 1] = xk1;
      out[static_cast<std::size_t>(k + 1)][i] = xk1;
    }
    x = next;
  }
  return out;
}

/// f(T, X): the right-hand side over a box (order-0 series).
template <int N, class F>
IVec<N> rhs_box(const F& f, const Interval& t, const IVec<N>& x) {
  std::array<Taylor<Interval>, N> xs;
  for (int i = 0; i < N; ++i) xs[i] = Taylor<Interval>(x[i]);
  const auto d = f(Taylor<Interval>(t), xs);
  IVec<N> out;
  for (int i = 0; i < N; ++i) out[i] = d[i][0];
  return out;
}

}  // namespace ftaudit::lemmas::reach
