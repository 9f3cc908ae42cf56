#pragma once
// Truncated Taylor series ("jets") in one variable s with double coefficients:
//   a(s) = a_0 + a_1 s + ... + a_K s^K,   K = order() <= kMaxOrder,
// with the standard recurrences of automatic Taylor-coefficient computation (Griewank and
// Walther, "Evaluating Derivatives", 2nd ed., SIAM 2008, ch. 13; Moore 1966):
//   c = a b:     c_k = sum_{j=0..k} a_j b_{k-j}
//   c = a / b:   c_k = (a_k - sum_{j=1..k} b_j c_{k-j}) / b_0
//   c = a^p:     c_0 = a_0^p,  c_k = 1/(k a_0) sum_{j=1..k} (p j - (k - j)) a_j c_{k-j}   (a_0 > 0)
//   s = sin a, c = cos a:  s_k = 1/k sum_{j=1..k} j a_j c_{k-j},  c_k = -1/k sum_{j=1..k} j a_j s_{k-j}
//   e = exp a:   e_k = 1/k sum_{j=1..k} j a_j e_{k-j};   l = log a: l_k = (a_k - 1/k sum_{j=1..k-1} j l_j a_{k-j}) /
//   a_0
// so that f(a(s)) is expanded to order K exactly (up to rounding) for any composition f.
// Along a trajectory x(t + s) = sum_k x_k s^k, a jet of alpha(x(t + s), t + s) has
// alpha'(t) = coefficient 1 and alpha''(t) = 2 coefficient 2: derivatives along the flow with
// no finite differences (the virtual laws of order n, src/control/backstepping_n.hpp).
// Where a power |a|^p, a^p or sig^p(a) that is not a polynomial in a meets a_0 = 0, the
// coefficients of order k < p are 0 and those of order k >= p do not exist: NaN.
// Two kinds, one class template (every recurrence written once):
//  - Jet: the order is a run-time value K <= 8; a constant is a series of order 0, and a
//    combination takes the larger order of its operands (a lower-order operand enters as its
//    zero extension: the coefficients above a series' order are stored as 0);
//  - FixedJet<K>: the order is the compile-time K of the type, so that the loops over the
//    coefficients unroll (the virtual laws of order n, whose orders 1..5 follow from n); a
//    constant is the series of order K with zero higher coefficients.
// Coefficient k of every operation depends on the coefficients 0..k of its operands only, by
// the same sums in the same order whatever the order of the series: a FixedJet<K> and a Jet
// of order K give the same coefficients, bit for bit (tests/core/jet_test.cpp), and a series
// computed to a higher order holds, below, the coefficients of the lower-order one.
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "src/core/upow.hpp"

namespace ftaudit {

template <int MaxOrder, bool Fixed>
class BasicJet {
  static_assert(MaxOrder >= 0);

 public:
  static constexpr int kMaxOrder = MaxOrder;

  /// The constant c (Jet: of order 0; FixedJet: of order K).
  BasicJet(double c = 0.0) {  // NOLINT: constants convert, as T(1.0) in generic code
    c_.fill(0.0);
    c_[0] = c;
  }
  /// The constant c as a series of order K (all higher coefficients 0).
  static BasicJet constant(int order, double c) {
    BasicJet j(c);
    j.set_order(order);
    return j;
  }
  /// The variable x0 + s (order K >= 1).
  static BasicJet variable(int order, double x0) {
    BasicJet j = constant(order, x0);
    if (order >= 1) j.c_[1] = 1.0;
    return j;
  }

  int order() const {
    if constexpr (Fixed)
      return MaxOrder;
    else
      return k_.k;
  }
  double operator[](int k) const { return c_[static_cast<std::size_t>(k)]; }
  /// Coefficient k <= order() (those above the order stay 0).
  double& operator[](int k) { return c_[static_cast<std::size_t>(k)]; }
  double value() const { return c_[0]; }
  /// d^k/ds^k a at s = 0, i.e. k! a_k.
  double derivative(int k) const {
    double f = 1.0;
    for (int i = 2; i <= k; ++i) f *= i;
    return f * c_[static_cast<std::size_t>(k)];
  }
  /// a'(s): the coefficients k a_k, of order K - 1 (FixedJet: of order K, its top coefficient
  /// 0, which the series of a' to order K would need a_{K+1} for).
  BasicJet derivative_series() const {
    BasicJet d = constant(order() > 0 ? order() - 1 : 0, 0.0);
    for (int k = 1; k <= order(); ++k) d[k - 1] = k * (*this)[k];
    return d;
  }
  /// The same series truncated or zero-extended to order K (Jet only).
  BasicJet with_order(int order) const requires(!Fixed) {
    BasicJet j = constant(order, 0.0);
    for (int k = 0; k <= order && k <= this->order(); ++k) j[k] = (*this)[k];
    return j;
  }

  friend BasicJet operator+(const BasicJet& a, const BasicJet& b) {
    BasicJet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.order(); ++k) c[k] = a[k] + b[k];
    return c;
  }
  friend BasicJet operator-(const BasicJet& a, const BasicJet& b) {
    BasicJet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.order(); ++k) c[k] = a[k] - b[k];
    return c;
  }
  friend BasicJet operator-(const BasicJet& a) {
    BasicJet c = constant(a.order(), 0.0);
    for (int k = 0; k <= c.order(); ++k) c[k] = -a[k];
    return c;
  }
  friend BasicJet operator*(const BasicJet& a, const BasicJet& b) {
    BasicJet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.order(); ++k) {
      double s = 0.0;
      for (int j = 0; j <= k; ++j) s += a[j] * b[k - j];
      c[k] = s;
    }
    return c;
  }
  friend BasicJet operator/(const BasicJet& a, const BasicJet& b) {
    BasicJet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.order(); ++k) {
      double s = a[k];
      for (int j = 1; j <= k; ++j) s -= b[j] * c[k - j];
      c[k] = s / b[0];
    }
    return c;
  }
  friend BasicJet sin(const BasicJet& a) { return sin_cos(a).first; }
  friend BasicJet cos(const BasicJet& a) { return sin_cos(a).second; }
  friend std::pair<BasicJet, BasicJet> sin_cos(const BasicJet& a) {
    BasicJet s = constant(a.order(), 0.0), c = constant(a.order(), 0.0);
    s[0] = std::sin(a[0]);
    c[0] = std::cos(a[0]);
    for (int k = 1; k <= a.order(); ++k) {
      double ss = 0.0, cc = 0.0;
      for (int j = 1; j <= k; ++j) {
        ss += j * a[j] * c[k - j];
        cc += j * a[j] * s[k - j];
      }
      s[k] = ss / k;
      c[k] = -cc / k;
    }
    return {s, c};
  }
  friend BasicJet exp(const BasicJet& a) {
    BasicJet e = constant(a.order(), 0.0);
    e[0] = std::exp(a[0]);
    for (int k = 1; k <= a.order(); ++k) {
      double s = 0.0;
      for (int j = 1; j <= k; ++j) s += j * a[j] * e[k - j];
      e[k] = s / k;
    }
    return e;
  }
  friend BasicJet log(const BasicJet& a) {
    BasicJet l = constant(a.order(), 0.0);
    l[0] = std::log(a[0]);
    for (int k = 1; k <= a.order(); ++k) {
      double s = 0.0;
      for (int j = 1; j < k; ++j) s += j * l[j] * a[k - j];
      l[k] = (a[k] - s / k) / a[0];
    }
    return l;
  }
  /// a^p for a_0 > 0, its value by upow (as the double-valued laws). At a_0 = 0 (a >= 0 near 0):
  /// a^p exactly for a non-negative integer p, else see at_zero.
  friend BasicJet ppow(const BasicJet& a, double p) {
    if (a[0] == 0.0) return is_integer(p, 0) ? ipow_jet(a, static_cast<int>(p)) : at_zero(a.order(), p);
    BasicJet c = constant(a.order(), 0.0);
    c[0] = upow(a[0], p);
    for (int k = 1; k <= a.order(); ++k) {
      double s = 0.0;
      for (int j = 1; j <= k; ++j) s += (p * j - (k - j)) * a[j] * c[k - j];
      c[k] = s / (k * a[0]);
    }
    return c;
  }
  /// sign(a) |a|^p (sig^p of the paper). At a_0 = 0: a^p exactly for an odd integer p, else see
  /// at_zero (with the value sig^p(0) = 0 for every p, as the double overload).
  friend BasicJet sigpow(const BasicJet& a, double p) {
    if (a[0] > 0.0) return ppow(a, p);
    if (a[0] < 0.0) return -ppow(-a, p);
    if (is_integer(p, 1) && std::fmod(p, 2.0) == 1.0) return ipow_jet(a, static_cast<int>(p));
    BasicJet c = at_zero(a.order(), p);
    c[0] = 0.0;
    return c;
  }
  /// |a|^p. At a_0 = 0: a^p exactly for an even non-negative integer p, else see at_zero.
  friend BasicJet abspow(const BasicJet& a, double p) {
    if (a[0] != 0.0) return a[0] < 0.0 ? ppow(-a, p) : ppow(a, p);
    if (is_integer(p, 0) && std::fmod(p, 2.0) == 0.0) return ipow_jet(a, static_cast<int>(p));
    return at_zero(a.order(), p);
  }

 private:
  static int common(const BasicJet& a, const BasicJet& b) { return a.order() > b.order() ? a.order() : b.order(); }
  static bool is_integer(double p, double lowest) { return p == std::floor(p) && p >= lowest; }
  /// A power |a|^p, a^p or sig^p(a) of a jet with a_0 = 0 where it is not a polynomial in a:
  /// the value 0^p; along the flow it is O(|t|^p) (|a(t)| <= C |t|) and C^k for k < p, so every
  /// coefficient of order 1 <= k < p is 0; from k >= p on NaN (for a = s the power has no Taylor
  /// coefficient there; for some a, such as s^2, it has one that this rule does not find).
  static BasicJet at_zero(int order, double p) {
    BasicJet c = constant(order, std::pow(0.0, p));
    for (int k = 1; k <= order; ++k) c[k] = k < p ? 0.0 : std::nan("");
    return c;
  }
  static BasicJet ipow_jet(const BasicJet& a, int n) {
    BasicJet y = constant(a.order(), 1.0);
    for (int i = 0; i < n; ++i) y = y * a;
    return y;
  }
  /// Jet: the order becomes K; FixedJet: K is the type's (and this does nothing).
  void set_order(int order) {
    if constexpr (!Fixed) k_.k = order;
  }

  struct RunTimeOrder {
    int k = 0;
  };
  struct CompileTimeOrder {};
  [[no_unique_address]] std::conditional_t<Fixed, CompileTimeOrder, RunTimeOrder> k_;
  std::array<double, MaxOrder + 1> c_;
};

/// A Taylor series of run-time order K <= 8.
using Jet = BasicJet<8, false>;
/// A Taylor series of the compile-time order K.
template <int K>
using FixedJet = BasicJet<K, true>;

template <int MaxOrder, bool Fixed>
inline double value(const BasicJet<MaxOrder, Fixed>& x) {
  return x.value();
}

}  // namespace ftaudit
