#pragma once
// Interval Taylor-mode automatic differentiation: truncated series in one variable s,
//   a(s) = a_0 + a_1 s + ... + a_K s^K,   K = order() <= kMaxOrder,
// whose coefficients lie in a ring C of lemmas/reach/coefficients.hpp (ia::Interval or
// Grad<N>). The recurrences are those of src/core/jet.hpp (Griewank & Walther, "Evaluating
// Derivatives", 2nd ed., SIAM 2008, ch. 13; Moore 1966), evaluated in C:
//   c = a b:     c_k = sum_{j=0..k} a_j b_{k-j}
//   c = a / b:   c_k = (a_k - sum_{j=1..k} b_j c_{k-j}) / b_0
//   s = sin a, c = cos a:  s_k = 1/k sum_{j=1..k} j a_j c_{k-j},  c_k = -1/k sum_{j=1..k} j a_j s_{k-j}
//   e = exp a:   e_k = 1/k sum_{j=1..k} j a_j e_{k-j}
//   t = tanh a:  t' = (1 - t^2) a',  t_k = 1/k sum_{j=1..k} j a_j w_{k-j},  w = 1 - t^2
//   r = sqrt a:  r_k = (a_k - sum_{j=1..k-1} r_j r_{k-j}) / (2 r_0)
//   a^n:         repeated squaring (n >= 0), 1 / a^{-n} (n < 0)
//   c = a^p:     c_0 = a_0^p, c_k = 1/(k a_0) sum_{j=1..k} (p j - (k - j)) a_j c_{k-j}   (a_0 > 0;
//                sig^p(a) = sign(a_0) |a|^p where 0 is not in a_0, else std::domain_error)
// Each recurrence is an identity between the exact coefficients of the composed analytic
// function (it is the coefficient comparison of a linear ODE the function satisfies), so
// evaluated in interval arithmetic over a set of inputs, every coefficient encloses the exact
// coefficients for all inputs of the set (inclusion property of the coefficient ring).
// Only the 0-th coefficient meets a transcendental function, through coef:: (MPFR-backed).
#include <array>
#include <cstddef>
#include <stdexcept>
#include <type_traits>

#include "lemmas/reach/coefficients.hpp"

namespace ftaudit::lemmas::reach {

template <class C>
class Taylor {
 public:
  static constexpr int kMaxOrder = 24;

  /// The constant c (order 0: combined with a series of order K it acts as one of order K).
  Taylor(double c = 0.0) : k_(0) { c_[0] = C(c); }  // NOLINT: constants convert, as T(1.0)
  Taylor(const C& c) : k_(0) { c_[0] = c; }         // NOLINT
  static Taylor constant(int order, const C& c) {
    if (order < 0 || order > kMaxOrder) throw std::out_of_range("Taylor: order out of range");
    Taylor t(c);
    t.k_ = order;
    for (int k = 1; k <= order; ++k) t.c_[static_cast<std::size_t>(k)] = C(0.0);
    return t;
  }
  /// The variable c + s (order >= 1).
  static Taylor variable(int order, const C& c) {
    Taylor t = constant(order, c);
    if (order >= 1) t[1] = C(1.0);
    return t;
  }

  int order() const { return k_; }
  const C& operator[](int k) const { return c_[static_cast<std::size_t>(k)]; }
  C& operator[](int k) { return c_[static_cast<std::size_t>(k)]; }

  friend Taylor operator+(const Taylor& a, const Taylor& b) {
    Taylor c = constant(common(a, b), C(0.0));
    for (int k = 0; k <= c.k_; ++k) c[k] = a.at(k) + b.at(k);
    return c;
  }
  friend Taylor operator-(const Taylor& a, const Taylor& b) {
    Taylor c = constant(common(a, b), C(0.0));
    for (int k = 0; k <= c.k_; ++k) c[k] = a.at(k) - b.at(k);
    return c;
  }
  friend Taylor operator-(const Taylor& a) {
    Taylor c = constant(a.k_, C(0.0));
    for (int k = 0; k <= c.k_; ++k) c[k] = -a[k];
    return c;
  }
  friend Taylor operator*(const Taylor& a, const Taylor& b) {
    if (a.k_ == 0) return b.scaled(a[0]);
    if (b.k_ == 0) return a.scaled(b[0]);
    Taylor c = constant(common(a, b), C(0.0));
    for (int k = 0; k <= c.k_; ++k) {
      C s = a.at(0) * b.at(k);
      for (int j = 1; j <= k; ++j) s = s + a.at(j) * b.at(k - j);
      c[k] = s;
    }
    return c;
  }
  friend Taylor operator/(const Taylor& a, const Taylor& b) {
    Taylor c = constant(common(a, b), C(0.0));
    for (int k = 0; k <= c.k_; ++k) {
      C s = a.at(k);
      for (int j = 1; j <= k; ++j) s = s - b.at(j) * c[k - j];
      c[k] = s / b[0];
    }
    return c;
  }
  friend Taylor sin(const Taylor& a) { return sin_cos(a)[0]; }
  friend Taylor cos(const Taylor& a) { return sin_cos(a)[1]; }
  friend std::array<Taylor, 2> sin_cos(const Taylor& a) {
    Taylor s = constant(a.k_, coef::sin(a[0])), c = constant(a.k_, coef::cos(a[0]));
    for (int k = 1; k <= a.k_; ++k) {
      C ss(0.0), cc(0.0);
      for (int j = 1; j <= k; ++j) {
        const C ja = C(static_cast<double>(j)) * a[j];
        ss = ss + ja * c[k - j];
        cc = cc + ja * s[k - j];
      }
      s[k] = ss / C(static_cast<double>(k));
      c[k] = -cc / C(static_cast<double>(k));
    }
    return {s, c};
  }
  friend Taylor exp(const Taylor& a) {
    Taylor e = constant(a.k_, coef::exp(a[0]));
    for (int k = 1; k <= a.k_; ++k) {
      C s(0.0);
      for (int j = 1; j <= k; ++j) s = s + C(static_cast<double>(j)) * a[j] * e[k - j];
      e[k] = s / C(static_cast<double>(k));
    }
    return e;
  }
  friend Taylor tanh(const Taylor& a) {
    Taylor t = constant(a.k_, coef::tanh(a[0]));
    Taylor w = constant(a.k_, C(1.0) - t[0] * t[0]);  // w = 1 - t^2, built as t grows
    for (int k = 1; k <= a.k_; ++k) {
      C s(0.0);
      for (int j = 1; j <= k; ++j) s = s + C(static_cast<double>(j)) * a[j] * w[k - j];
      t[k] = s / C(static_cast<double>(k));
      C tt(0.0);  // (t^2)_k
      for (int j = 0; j <= k; ++j) tt = tt + t[j] * t[k - j];
      w[k] = -tt;
    }
    return t;
  }
  friend Taylor sqrt(const Taylor& a) {
    Taylor r = constant(a.k_, coef::sqrt(a[0]));
    const C two_r0 = C(2.0) * r[0];
    for (int k = 1; k <= a.k_; ++k) {
      C s = a[k];
      for (int j = 1; j < k; ++j) s = s - r[j] * r[k - j];
      r[k] = s / two_r0;
    }
    return r;
  }
  /// a^p, p an interval, every value of a_0 > 0 (else std::domain_error).
  friend Taylor pow(const Taylor& a, const Interval& p) {
    if (!(coef::val(a[0]).lower() > 0.0)) throw std::domain_error("Taylor pow: base not > 0");
    Taylor c = constant(a.k_, coef::pow(a[0], p));
    const C pc(p);
    for (int k = 1; k <= a.k_; ++k) {
      C s(0.0);
      for (int j = 1; j <= k; ++j)
        s = s + (pc * C(static_cast<double>(j)) - C(static_cast<double>(k - j))) * a[j] * c[k - j];
      c[k] = s / (C(static_cast<double>(k)) * a[0]);
    }
    return c;
  }
  /// sign(a) |a|^p where the sign of a_0 is decided (else std::domain_error: at a_0 = 0 the
  /// derivative of sig^p, p < 1, is unbounded).
  friend Taylor sig_pow(const Taylor& a, const Interval& p) {
    if constexpr (std::is_same_v<C, Interval>) {
      if (a.k_ == 0) return Taylor(ia::sig_pow(a[0], p));  // a value: no derivative needed
    }
    if (coef::val(a[0]).lower() > 0.0) return pow(a, p);
    if (coef::val(a[0]).upper() < 0.0) return -pow(-a, p);
    throw std::domain_error("Taylor sig_pow: sign of the argument undecided");
  }
  friend Taylor powi(const Taylor& a, int n) {
    if (n < 0) return Taylor(1.0) / powi(a, -n);
    Taylor result = constant(a.k_, C(1.0)), base = a;
    for (; n > 0; n >>= 1) {
      if (n & 1) result = result * base;
      if (n > 1) base = base * base;
    }
    return result;
  }

 private:
  static int common(const Taylor& a, const Taylor& b) { return a.k_ > b.k_ ? a.k_ : b.k_; }
  C at(int k) const { return k <= k_ ? c_[static_cast<std::size_t>(k)] : C(0.0); }
  Taylor scaled(const C& f) const {
    Taylor c = *this;
    for (int k = 0; k <= k_; ++k) c[k] = f * c_[static_cast<std::size_t>(k)];
    return c;
  }

  int k_;
  std::array<C, kMaxOrder + 1> c_{};
};

}  // namespace ftaudit::lemmas::reach
