#pragma once
// The coefficient rings of the interval Taylor series of lemmas/reach/taylor.hpp:
//  * ia::Interval (lemmas/interval/interval.hpp): outward-rounded + - * / sqrt, MPFR-backed
//    sin, cos, exp, tanh; every result has the inclusion property.
//  * Grad<N>: an interval value with an interval gradient in N seed directions (forward-mode
//    automatic differentiation over intervals). Each operation is the chain rule evaluated in
//    interval arithmetic, so over a box X of seeds the value part encloses f(X) and the
//    gradient part encloses {Df(x) : x in X} (the derivative of a composition of the
//    operations below is the composition of their derivatives; each factor is an interval
//    enclosure of the exact factor over X). Taylor series over Grad<N> give the Taylor
//    coefficients of the solution together with those of the variational equation.
// The functions are in namespace coef and called qualified, so that the Taylor recurrences
// never pick up Boost's transcendental functions (which trust libm) by argument-dependent lookup.
#include <array>

#include "lemmas/interval/interval.hpp"

namespace ftaudit::lemmas::reach {

using ia::Interval;

template <int N>
struct Grad {
  Interval v{0.0};
  std::array<Interval, N> d{};

  Grad() { d.fill(Interval(0.0)); }
  Grad(double c) : v(c) { d.fill(Interval(0.0)); }           // NOLINT: constants convert
  Grad(const Interval& c) : v(c) { d.fill(Interval(0.0)); }  // NOLINT
  static Grad seed(const Interval& value, int direction) {
    Grad g(value);
    g.d[static_cast<std::size_t>(direction)] = Interval(1.0);
    return g;
  }

  friend Grad operator+(const Grad& a, const Grad& b) {
    Grad c(a.v + b.v);
    for (int i = 0; i < N; ++i) c.d[i] = a.d[i] + b.d[i];
    return c;
  }
  friend Grad operator-(const Grad& a, const Grad& b) {
    Grad c(a.v - b.v);
    for (int i = 0; i < N; ++i) c.d[i] = a.d[i] - b.d[i];
    return c;
  }
  friend Grad operator-(const Grad& a) {
    Grad c(-a.v);
    for (int i = 0; i < N; ++i) c.d[i] = -a.d[i];
    return c;
  }
  friend Grad operator*(const Grad& a, const Grad& b) {
    Grad c(a.v * b.v);
    for (int i = 0; i < N; ++i) c.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return c;
  }
  friend Grad operator/(const Grad& a, const Grad& b) {
    Grad c(a.v / b.v);
    for (int i = 0; i < N; ++i) c.d[i] = (a.d[i] - c.v * b.d[i]) / b.v;
    return c;
  }
  /// The value times an interval derivative factor: the chain rule of a unary function.
  Grad chain(const Interval& value, const Interval& factor) const {
    Grad c(value);
    for (int i = 0; i < N; ++i) c.d[i] = factor * d[i];
    return c;
  }
};

namespace coef {

inline Interval sin(const Interval& x) {
  return ia::sin(x);
}
inline Interval cos(const Interval& x) {
  return ia::cos(x);
}
inline Interval exp(const Interval& x) {
  return ia::exp(x);
}
inline Interval tanh(const Interval& x) {
  return ia::tanh(x);
}
inline Interval sqrt(const Interval& x) {
  return ia::sqrt(x);
}
/// x^p for x > 0 (interval exponent).
inline Interval pow(const Interval& x, const Interval& p) {
  return ia::pow(x, p);
}
/// The enclosure a coefficient stands for (its value part).
inline const Interval& val(const Interval& x) {
  return x;
}
/// 1/k, enclosed.
inline Interval inverse(int k) {
  return Interval(1.0) / Interval(static_cast<double>(k));
}

template <int N>
Grad<N> sin(const Grad<N>& a) {
  return a.chain(ia::sin(a.v), ia::cos(a.v));
}
template <int N>
Grad<N> cos(const Grad<N>& a) {
  return a.chain(ia::cos(a.v), -ia::sin(a.v));
}
template <int N>
Grad<N> exp(const Grad<N>& a) {
  const Interval e = ia::exp(a.v);
  return a.chain(e, e);
}
template <int N>
Grad<N> tanh(const Grad<N>& a) {
  const Interval t = ia::tanh(a.v);
  return a.chain(t, Interval(1.0) - ia::square(t));
}
template <int N>
Grad<N> sqrt(const Grad<N>& a) {
  const Interval s = ia::sqrt(a.v);
  return a.chain(s, Interval(1.0) / (Interval(2.0) * s));
}

template <int N>
Grad<N> pow(const Grad<N>& a, const Interval& p) {  // a > 0
  return a.chain(ia::pow(a.v, p), p * ia::pow(a.v, p - Interval(1.0)));
}
template <int N>
const Interval& val(const Grad<N>& x) {
  return x.v;
}

}  // namespace coef

}  // namespace ftaudit::lemmas::reach
