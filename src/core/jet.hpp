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
// Where a power p < 1 meets a_0 = 0 the series does not exist: the higher coefficients are NaN.
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace ftaudit {

class Jet {
 public:
  static constexpr int kMaxOrder = 8;

  /// The constant c (order 0: combined with a series of order K it acts as one of order K).
  Jet(double c = 0.0) : k_(0) {  // NOLINT: constants convert, as T(1.0) in generic code
    c_.fill(0.0);
    c_[0] = c;
  }
  /// The constant c as a series of order K (all higher coefficients 0).
  static Jet constant(int order, double c) {
    Jet j(c);
    j.k_ = order;
    return j;
  }
  /// The variable x0 + s (order K >= 1).
  static Jet variable(int order, double x0) {
    Jet j = constant(order, x0);
    if (order >= 1) j.c_[1] = 1.0;
    return j;
  }

  int order() const { return k_; }
  double operator[](int k) const { return c_[static_cast<std::size_t>(k)]; }
  double& operator[](int k) { return c_[static_cast<std::size_t>(k)]; }
  double value() const { return c_[0]; }
  /// d^k/ds^k a at s = 0, i.e. k! a_k.
  double derivative(int k) const {
    double f = 1.0;
    for (int i = 2; i <= k; ++i) f *= i;
    return f * c_[static_cast<std::size_t>(k)];
  }
  /// a'(s) as a series of order K - 1 (the coefficients k a_k).
  Jet derivative_series() const {
    Jet d = constant(k_ > 0 ? k_ - 1 : 0, 0.0);
    for (int k = 1; k <= k_; ++k) d[k - 1] = k * (*this)[k];
    return d;
  }
  /// The same series truncated or zero-extended to order K.
  Jet with_order(int order) const {
    Jet j = constant(order, 0.0);
    for (int k = 0; k <= order && k <= k_; ++k) j[k] = (*this)[k];
    return j;
  }

  friend Jet operator+(const Jet& a, const Jet& b) {
    Jet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.k_; ++k) c[k] = a.at(k) + b.at(k);
    return c;
  }
  friend Jet operator-(const Jet& a, const Jet& b) {
    Jet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.k_; ++k) c[k] = a.at(k) - b.at(k);
    return c;
  }
  friend Jet operator-(const Jet& a) {
    Jet c = constant(a.k_, 0.0);
    for (int k = 0; k <= c.k_; ++k) c[k] = -a[k];
    return c;
  }
  friend Jet operator*(const Jet& a, const Jet& b) {
    Jet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.k_; ++k) {
      double s = 0.0;
      for (int j = 0; j <= k; ++j) s += a.at(j) * b.at(k - j);
      c[k] = s;
    }
    return c;
  }
  friend Jet operator/(const Jet& a, const Jet& b) {
    Jet c = constant(common(a, b), 0.0);
    for (int k = 0; k <= c.k_; ++k) {
      double s = a.at(k);
      for (int j = 1; j <= k; ++j) s -= b.at(j) * c[k - j];
      c[k] = s / b[0];
    }
    return c;
  }
  friend Jet sin(const Jet& a) { return sin_cos(a).first; }
  friend Jet cos(const Jet& a) { return sin_cos(a).second; }
  friend std::pair<Jet, Jet> sin_cos(const Jet& a) {
    Jet s = constant(a.k_, 0.0), c = constant(a.k_, 0.0);
    s[0] = std::sin(a[0]);
    c[0] = std::cos(a[0]);
    for (int k = 1; k <= a.k_; ++k) {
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
  friend Jet exp(const Jet& a) {
    Jet e = constant(a.k_, 0.0);
    e[0] = std::exp(a[0]);
    for (int k = 1; k <= a.k_; ++k) {
      double s = 0.0;
      for (int j = 1; j <= k; ++j) s += j * a[j] * e[k - j];
      e[k] = s / k;
    }
    return e;
  }
  friend Jet log(const Jet& a) {
    Jet l = constant(a.k_, 0.0);
    l[0] = std::log(a[0]);
    for (int k = 1; k <= a.k_; ++k) {
      double s = 0.0;
      for (int j = 1; j < k; ++j) s += j * l[j] * a[k - j];
      l[k] = (a[k] - s / k) / a[0];
    }
    return l;
  }
  /// a^p for a_0 > 0 (a_0 = 0: value 0^p, the rest NaN unless p is a non-negative integer).
  friend Jet ppow(const Jet& a, double p) {
    Jet c = constant(a.k_, 0.0);
    if (a[0] == 0.0) {
      if (p == std::floor(p) && p >= 0.0) return ipow_jet(a, static_cast<int>(p));
      c[0] = std::pow(0.0, p);
      for (int k = 1; k <= a.k_; ++k) c[k] = std::nan("");
      return c;
    }
    c[0] = std::pow(a[0], p);
    for (int k = 1; k <= a.k_; ++k) {
      double s = 0.0;
      for (int j = 1; j <= k; ++j) s += (p * j - (k - j)) * a[j] * c[k - j];
      c[k] = s / (k * a[0]);
    }
    return c;
  }
  /// sign(a) |a|^p (sig^p of the paper) for a_0 != 0; at a_0 = 0 see ppow.
  friend Jet sigpow(const Jet& a, double p) {
    if (a[0] > 0.0) return ppow(a, p);
    if (a[0] < 0.0) return -ppow(-a, p);
    if (p == 1.0) return a;
    Jet c = constant(a.k_, 0.0);
    for (int k = 1; k <= a.k_; ++k) c[k] = std::nan("");
    return c;
  }
  /// |a|^p
  friend Jet abspow(const Jet& a, double p) { return a[0] < 0.0 ? ppow(-a, p) : ppow(a, p); }

 private:
  static int common(const Jet& a, const Jet& b) { return a.k_ > b.k_ ? a.k_ : b.k_; }
  double at(int k) const { return k <= k_ ? c_[static_cast<std::size_t>(k)] : 0.0; }
  static Jet ipow_jet(const Jet& a, int n) {
    Jet y = constant(a.k_, 1.0);
    for (int i = 0; i < n; ++i) y = y * a;
    return y;
  }

  int k_;
  std::array<double, kMaxOrder + 1> c_;
};

inline double value(const Jet& x) {
  return x.value();
}

}  // namespace ftaudit
