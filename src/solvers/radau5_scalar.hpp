#pragma once
// Radau IIA with 3 stages, order 5 (Hairer & Wanner, Solving ODEs II, Sec. IV.8; their
// RADAU5 code), for ONE scalar ODE y' = f(t, y), with Newton's iteration carried out in a
// reparametrised unknown s, y = Y(s) (Y smooth and strictly increasing):
//
//   collocation equations   Y(S_i) = y0 + h sum_j a_ij F(t0 + c_j h, S_j),   F(t, s) = f(t, Y(s)),
//
// which are exactly the Radau IIA stage equations for y; only the unknowns are S_i = Y^{-1}(Y_i).
// Why: for the FTDO's error f = d'(t) - kd (c1 sig^iota(y) + c2 sig^varsigma(y)) (eq. 18) the
// Jacobian df/dy ~ |y|^{iota-1} is unbounded at y = 0, and Newton in y cycles there (for
// sig^{1/2}: x -> -x). With y = sig^{1/iota}(s), F = d' - kd (c1 s + c2 sig^{varsigma/iota}(s)) is
// smooth and dG/dS is bounded, so full Newton (the exact 3x3 Jacobian at every iterate) converges
// quadratically.
//
//   c = ((4 - sqrt6)/10, (4 + sqrt6)/10, 1),  A = Radau IIA (Hairer-Wanner Table IV.5.6).
//   Error estimate (RADAU5's, Hairer-Wanner IV.8 eqs. 8.19-8.20), z_i = Y_i - y0, f0 = f(t0, y0):
//     err = gamma0 (1 - gamma0 h J)^{-1} (h f0 + e1 z1 + e2 z2 + e3 z3),
//     gamma0 = 1/u1, u1 = 30 / (6 + 81^{1/3} - 9^{1/3}) (the real eigenvalue of A^{-1}),
//     (e1, e2, e3) = (-(13 + 7 sqrt6)/3, (-13 + 7 sqrt6)/3, -1/3), J = df/dy(t0, y0);
//   after a first or a rejected step an estimate > 1 is filtered once more with f(t0, y0 + err).
//   The tolerance is used as given: RADAU5's relaxation rtol -> 0.1 rtol^{2/3} is NOT applied, so
//   the estimate (an O(h^4) quantity, like the dense output's error) is held below one local
//   tolerance sc = P.scale(t0, y0).
//   Step size: h_new = h / max(1/8, min(5, err^{1/4} / fac)), fac = min(0.9, 0.9 (2 N + 1) / (2 N + k)),
//   N = max Newton iterations, k = iterations used; h x 0.1 after a rejected first step, h / 2 after
//   a Newton failure (no convergence in N iterations, a non-finite iterate, or a contraction
//   factor >= 0.99).
// Dense output: the collocation polynomial (degree 3, through (t0, y0), (t0 + c_i h, Y_i)),
// returned as its coefficients in powers of (t - t1), t1 = t0 + h.
//
// P (duck-typed, inlined): double Y(s), dY(s), S(y) (= Y^{-1}), F(t, s), dF_ds(t, s),
// dfdy(t, y) (finite; used only in the error filter), scale(t, y) (> 0: one local tolerance).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ftaudit::sim {

template <class P>
class ScalarRadau5 {
 public:
  enum class Status { ok, error_test_failures, newton_failures };
  struct Step {
    double t1, y1;
    std::array<double, 4> poly;   // y(t) = sum_k poly[k] (t - t1)^k on [t0, t1]
    std::array<double, 4> spoly;  // the same collocation cubic for S: y(t) ~ Y(sum_k spoly[k] (t - t1)^k)
    int newton_iterations;
  };
  static constexpr int kMaxNewton = 7;

  ScalarRadau5(const P& p, double t0, double y0) : p_(p), t_(t0), y_(y0), s_(p.S(y0)) {}

  double t() const { return t_; }
  double y() const { return y_; }
  long rhs_evals() const { return nf_; }
  long rejected() const { return nrej_; }

  /// One accepted step towards t_end (never past it). Status::ok fills out.
  Status step(double t_end, Step& out) {
    const Coefficients& K = coefficients();
    const auto& c = K.c;
    const auto& A = K.A;
    const auto& e = K.e;
    const double gamma0 = K.gamma0;
    if (!have_f0_) {
      f0_ = p_.F(t_, s_);
      ++nf_;
      have_f0_ = true;
    }
    const double sc = p_.scale(t_, y_);
    if (h_ <= 0.0) h_ = initial_step(t_end, sc);
    bool reject = false;
    for (;;) {
      if (h_ < hmin()) return last_failure_newton_ ? Status::newton_failures : Status::error_test_failures;
      const double h = std::min(h_, t_end - t_);
      const bool last = h == t_end - t_;
      // Newton in S
      double S[3], Y[3], dfs[3], tj[3];
      for (int j = 0; j < 3; ++j) {
        tj[j] = t_ + c[j] * h;
        S[j] = guess(c[j] * h);
        Y[j] = p_.Y(S[j]);
      }
      int its = 0;
      bool conv = false;
      double prev_norm = 0.0;
      for (its = 1; its <= kMaxNewton; ++its) {
        double F[3];
        for (int j = 0; j < 3; ++j) {
          F[j] = p_.F(tj[j], S[j]);
          dfs[j] = p_.dF_ds(tj[j], S[j]);
        }
        nf_ += 3;
        double M[3][3], b[3];
        for (int i = 0; i < 3; ++i) {
          b[i] = -(Y[i] - y_ - h * (A[i][0] * F[0] + A[i][1] * F[1] + A[i][2] * F[2]));
          for (int j = 0; j < 3; ++j) M[i][j] = (i == j ? p_.dY(S[i]) : 0.0) - h * A[i][j] * dfs[j];
        }
        if (!solve3(M, b)) break;
        double norm = 0.0;
        for (int j = 0; j < 3; ++j) {
          S[j] += b[j];
          const double Yn = p_.Y(S[j]);
          norm = std::max(norm, std::fabs(Yn - Y[j]) / sc);
          Y[j] = Yn;  // Y(S) of the new iterate: the stage values once converged
        }
        if (!std::isfinite(norm)) break;
        if (its > 1 && norm > 0.99 * prev_norm && norm > kNewtonTol) break;  // no contraction
        prev_norm = norm;
        if (norm <= kNewtonTol) {
          conv = true;
          break;
        }
      }
      if (!conv) {
        h_ *= 0.5;
        reject = true;
        last_failure_newton_ = true;
        ++nrej_;
        continue;
      }
      // error estimate
      const double J = p_.dfdy(t_, y_);
      const double filt = gamma0 / (1.0 - gamma0 * h * J);
      const double ez = e[0] * (Y[0] - y_) + e[1] * (Y[1] - y_) + e[2] * (Y[2] - y_);
      double errv = filt * (h * f0_ + ez);
      double err = std::fabs(errv) / sc;
      if (err >= 1.0 && (first_ || reject)) {
        const double fy = p_.F(t_, p_.S(y_ + errv));
        ++nf_;
        errv = filt * (h * fy + ez);
        err = std::fabs(errv) / sc;
      }
      // dense-output test: the two O(h^4) interpolants (the collocation cubic of y and Y of the
      // collocation cubic of S) must agree to one tolerance at the middle and the quarter points
      const std::array<double, 4> my = cubic(y_, Y[0], Y[1], Y[2]), ms = cubic(s_, S[0], S[1], S[2]);
      for (double tau : {-0.75, -0.5, -0.25}) {
        const double vy = my[0] + tau * (my[1] + tau * (my[2] + tau * my[3]));
        const double vs = ms[0] + tau * (ms[1] + tau * (ms[2] + tau * ms[3]));
        err = std::max(err, std::fabs(vy - p_.Y(vs)) / sc);
      }
      {
        // defect test at the middle: u = Y(s-cubic) should satisfy u' = f(t, u); its defect,
        // filtered like the error estimate, approximates the dense output's error both where the
        // equation is stiff (defect / |J|) and where it is not (h defect)
        const double tau = -0.5, tm = t_ + (1.0 + tau) * h;
        const double sm = ms[0] + tau * (ms[1] + tau * (ms[2] + tau * ms[3]));
        const double dsm = (ms[1] + tau * (2.0 * ms[2] + 3.0 * tau * ms[3])) / h;
        const double defect = p_.dY(sm) * dsm - p_.F(tm, sm);
        ++nf_;
        const double Jm = p_.dfdy(tm, p_.Y(sm));
        err = std::max(err, std::fabs(gamma0 * h * defect / (1.0 - gamma0 * h * Jm)) / sc);
      }
      if (!std::isfinite(err)) err = 1e10;
      err = std::max(err, 1e-10);
      const double fac = std::min(0.9, 0.9 * (2.0 * kMaxNewton + 1.0) / (2.0 * kMaxNewton + its));
      const double quot = std::max(0.125, std::min(5.0, std::pow(err, 0.25) / fac));
      const double hnew = h / quot;
      if (err >= 1.0) {
        h_ = (first_ ? 0.1 * h : hnew);
        reject = true;
        last_failure_newton_ = false;
        ++nrej_;
        continue;
      }
      // accepted
      out.t1 = last ? t_end : t_ + h;
      out.y1 = Y[2];
      out.newton_iterations = its;
      out.poly = scaled(my, h);
      out.spoly = scaled(ms, h);
      mS_ = ms;  // Newton's guess for the next step (guess())
      hprev_ = h;
      t_ = out.t1;
      y_ = Y[2];
      s_ = S[2];
      f0_ = p_.F(tj[2], S[2]);  // f at the new (t0, y0): stage 3 sits at t1 (c3 = 1)
      ++nf_;
      first_ = false;
      if (!last) h_ = reject ? std::min(hnew, h) : hnew;  // no growth right after a rejection
      return Status::ok;
    }
  }

 private:
  static constexpr double kNewtonTol = 1e-4;  // in local tolerances (RADAU5's fnewt for rtol 1e-8)

  /// Hairer-Wanner's first guess h0 = 0.01 |y0| / |f0| (both in local tolerances; 1e-6 when
  /// either is tiny), at most 0.01 and at least 100 times the smallest step.
  double initial_step(double t_end, double sc) const {
    const double d0 = std::fabs(y_) / sc, d1 = std::fabs(f0_) / sc;
    const double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    return std::min({std::max(h, 100.0 * hmin()), 1e-2, t_end - t_});
  }
  /// The smallest step tried before a failure is reported.
  double hmin() const { return 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(t_)); }

  /// The method's constants (from sqrt 6 and cube roots), computed once.
  struct Coefficients {
    double c[3], A[3][3], e[3], gamma0;
    double x[4];  // cubic()'s nodes in tau = (t - t1)/h: (0, c2 - 1, c1 - 1, -1)
  };
  static const Coefficients& coefficients() {
    static const Coefficients K = [] {
      const double sq6 = std::sqrt(6.0);
      Coefficients k{{(4.0 - sq6) / 10.0, (4.0 + sq6) / 10.0, 1.0},
                     {{(88.0 - 7.0 * sq6) / 360.0, (296.0 - 169.0 * sq6) / 1800.0, (-2.0 + 3.0 * sq6) / 225.0},
                      {(296.0 + 169.0 * sq6) / 1800.0, (88.0 + 7.0 * sq6) / 360.0, (-2.0 - 3.0 * sq6) / 225.0},
                      {(16.0 - sq6) / 36.0, (16.0 + sq6) / 36.0, 1.0 / 9.0}},
                     {-(13.0 + 7.0 * sq6) / 3.0, (-13.0 + 7.0 * sq6) / 3.0, -1.0 / 3.0},
                     (6.0 + std::cbrt(81.0) - std::cbrt(9.0)) / 30.0,
                     {0.0, (4.0 + sq6) / 10.0 - 1.0, (4.0 - sq6) / 10.0 - 1.0, -1.0}};
      return k;
    }();
    return K;
  }
  /// Newton's starting value at t_ + dt: the last step's S-collocation polynomial extrapolated
  /// (S is smooth where y = Y(S) is not), or on the first step S of the Euler predictor
  /// y0 + dt f0 (s_ itself can be far off: from y0 = 0 the first Newton iterate of s is then
  /// the quasi-steady value, many times the solution's, for Y(s) = s|s|).
  double guess(double dt) const {
    if (hprev_ <= 0.0) return p_.S(y_ + dt * f0_);
    const double tau = dt / hprev_;
    return mS_[0] + tau * (mS_[1] + tau * (mS_[2] + tau * mS_[3]));
  }
  /// Monomial coefficients in tau = (t - t1)/h of the cubic through (tau_k, v_k),
  /// tau = (0, c2 - 1, c1 - 1, -1) for v = (v3, v2, v1, v0) (Newton's divided differences).
  static std::array<double, 4> cubic(double v0, double v1, double v2, double v3) {
    const auto& x = coefficients().x;
    double d[4] = {v3, v2, v1, v0};
    for (int k = 1; k < 4; ++k)
      for (int i = 3; i >= k; --i) d[i] = (d[i] - d[i - 1]) / (x[i] - x[i - k]);
    // p = d0 + d1 tau + d2 tau (tau - x1) + d3 tau (tau - x1)(tau - x2)
    return {d[0], d[1] - d[2] * x[1] + d[3] * x[1] * x[2], d[2] - d[3] * (x[1] + x[2]), d[3]};
  }
  /// tau-coefficients -> (t - t1)-coefficients.
  static std::array<double, 4> scaled(std::array<double, 4> m, double h) {
    double hk = 1.0;
    for (int k = 1; k < 4; ++k) {
      hk *= h;
      m[k] /= hk;
    }
    return m;
  }
  static bool solve3(double M[3][3], double b[3]) {
    for (int k = 0; k < 3; ++k) {
      int piv = k;
      for (int i = k + 1; i < 3; ++i)
        if (std::fabs(M[i][k]) > std::fabs(M[piv][k])) piv = i;
      if (!(std::fabs(M[piv][k]) > 0.0)) return false;
      if (piv != k) {
        for (int j = 0; j < 3; ++j) std::swap(M[k][j], M[piv][j]);
        std::swap(b[k], b[piv]);
      }
      for (int i = k + 1; i < 3; ++i) {
        const double l = M[i][k] / M[k][k];
        for (int j = k; j < 3; ++j) M[i][j] -= l * M[k][j];
        b[i] -= l * b[k];
      }
    }
    for (int k = 2; k >= 0; --k) {
      double s = b[k];
      for (int j = k + 1; j < 3; ++j) s -= M[k][j] * b[j];
      b[k] = s / M[k][k];
    }
    return true;
  }

  P p_;
  double t_, y_, s_;
  double f0_ = 0.0;
  bool have_f0_ = false;
  double h_ = 0.0;
  bool first_ = true;
  bool last_failure_newton_ = false;
  std::array<double, 4> mS_{};
  double hprev_ = 0.0;
  long nf_ = 0, nrej_ = 0;
};

}  // namespace ftaudit::sim
