// ScalarRadau5 (src/solvers/radau5_scalar.hpp): Radau IIA(5) for one scalar ODE, Newton in s.
// Each problem has a closed-form solution; the checks are on the step ends and on the dense
// output between them, and each has a mutated twin that must fail the same check.
#include "src/solvers/radau5_scalar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "src/control/sigpow.hpp"

namespace {
using ftaudit::sim::ScalarRadau5;
using ftaudit::sim::sigpow;

// y' = lambda y + cos t (stiff for lambda << 0), y = s. Exact:
//   y(t) = C e^{lambda t} + (sin t - lambda cos t) / (1 + lambda^2),  C = y0 + lambda / (1 + lambda^2).
struct Linear {
  double lambda, rtol, atol;
  double Y(double s) const { return s; }
  double dY(double) const { return 1.0; }
  double S(double y) const { return y; }
  double F(double t, double s) const { return lambda * s + std::cos(t); }
  double dF_ds(double, double) const { return lambda; }
  double dfdy(double, double) const { return lambda; }
  double scale(double, double y) const { return rtol * std::fabs(y) + atol; }
  double exact(double t, double y0) const {
    const double q = 1.0 + lambda * lambda;
    return (y0 + lambda / q) * std::exp(lambda * t) + (std::sin(t) - lambda * std::cos(t)) / q;
  }
};

// y' = -k sig^{1/2}(y): finite-time extinction, y = sig^2(s), F = -k s.
// Exact: sqrt(y) = sqrt(y0) - k t / 2 until t* = 2 sqrt(y0) / k, then y = 0.
// mutated twin: S is not Y's inverse (s = 1.01 sig^{1/2}(y)): the start value is wrong.
struct Extinction {
  double k, rtol, atol;
  double s_factor = 1.0;
  double Y(double s) const { return sigpow(s, 2.0); }
  double dY(double s) const { return 2.0 * std::fabs(s); }
  double S(double y) const { return s_factor * sigpow(y, 0.5); }
  double F(double, double s) const { return -k * s; }
  double dF_ds(double, double) const { return -k; }
  double dfdy(double, double y) const {
    return y == 0.0 ? -1e12 : std::fmax(-1e12, -0.5 * k / std::sqrt(std::fabs(y)));
  }
  double scale(double, double y) const { return rtol * std::fabs(y) + atol; }
  static double exact(double t, double y0, double k) {
    const double r = std::sqrt(y0) - 0.5 * k * t;
    return r > 0.0 ? r * r : 0.0;
  }
};

template <class P, class Exact>
struct Run {
  double worst_end = 0.0, worst_dense = 0.0;
  long steps = 0;
  bool ok = true;
};

/// Integrates to t_end; the worst error at the step ends and, through the stored cubic
/// (of y, or of s mapped by Y), at 7 points inside every step that starts after t_dense.
template <class P, class Exact>
Run<P, Exact> integrate(const P& p, double y0, double t_end, Exact exact, bool dense_in_s, double t_dense = 0.0) {
  Run<P, Exact> r;
  ScalarRadau5<P> R(p, 0.0, y0);
  typename ScalarRadau5<P>::Step st{};
  double t0 = 0.0;
  while (R.t() < t_end) {
    if (R.step(t_end, st) != ScalarRadau5<P>::Status::ok || ++r.steps > 100000) {
      r.ok = false;
      return r;
    }
    r.worst_end = std::max(r.worst_end, std::fabs(st.y1 - exact(st.t1)));
    for (int k = 1; k < 8; ++k) {
      const double t = t0 + (st.t1 - t0) * k / 8.0, dt = t - st.t1;
      if (t0 < t_dense) continue;
      const auto& c = dense_in_s ? st.spoly : st.poly;
      double v = c[0] + dt * (c[1] + dt * (c[2] + dt * c[3]));
      if (dense_in_s) v = p.Y(v);
      r.worst_dense = std::max(r.worst_dense, std::fabs(v - exact(t)));
    }
    t0 = st.t1;
  }
  return r;
}

TEST(ScalarRadau5, SolvesAStiffLinearEquationToItsToleranceAtStepEndsAndInBetween) {
  for (double lambda : {-1.0, -1e3, -1e6}) {
    const Linear p{lambda, 1e-8, 1e-10};
    // the dense output is checked after the initial layer e^{lambda t} (20 time constants):
    // inside it the cubic of a step much longer than 1/|lambda| does not resolve it
    auto r = integrate(
        p, 1.0, 10.0, [&](double t) { return p.exact(t, 1.0); }, false, 20.0 / -lambda);
    ASSERT_TRUE(r.ok) << "lambda = " << lambda;
    // one local tolerance is ~1e-8 here; a global error of a few tolerances is expected
    EXPECT_LT(r.worst_end, 1e-7) << "lambda = " << lambda;
    EXPECT_LT(r.worst_dense, 1e-7) << "lambda = " << lambda;
    EXPECT_LT(r.steps, 2000) << "lambda = " << lambda;  // an explicit method would need > 10 |lambda| steps
  }
}

TEST(ScalarRadau5, TightensWithTheTolerance) {
  const Linear loose{-50.0, 1e-5, 1e-7}, tight{-50.0, 1e-10, 1e-12};
  auto a = integrate(
      loose, 1.0, 5.0, [&](double t) { return loose.exact(t, 1.0); }, false);
  auto b = integrate(
      tight, 1.0, 5.0, [&](double t) { return tight.exact(t, 1.0); }, false);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_GT(b.steps, a.steps);
  EXPECT_LT(b.worst_dense, 1e-3 * a.worst_dense + 1e-12);
}

TEST(ScalarRadau5, FollowsAFiniteTimeExtinctionThroughTheNonLipschitzPoint) {
  const double k = 3.0, y0 = 0.5;  // extinction at t* = 2 sqrt(0.5) / 3 = 0.4714
  const Extinction p{k, 1e-8, 1e-10};
  auto r = integrate(
      p, y0, 2.0, [&](double t) { return Extinction::exact(t, y0, k); }, true);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.worst_end, 1e-9);
  EXPECT_LT(r.worst_dense, 1e-9);
}

TEST(ScalarRadau5, AStartValueOffByOnePercentInSIsDetectedByTheSameCheck) {
  // mutated twin of the test above
  const double k = 3.0, y0 = 0.5;
  Extinction p{k, 1e-8, 1e-10};
  p.s_factor = 1.01;
  auto r = integrate(
      p, y0, 2.0, [&](double t) { return Extinction::exact(t, y0, k); }, true);
  // either the run stops (y0 != Y(S(y0)): the two interpolants never agree) or it is far off
  EXPECT_TRUE(!r.ok || r.worst_dense > 1e-3) << r.worst_dense;
}

TEST(ScalarRadau5, ACubicInYInsteadOfSIsLessAccurateThroughTheNonLipschitzPoint) {
  // why the track stores the s-cubic: the y-cubic of the same steps across t* is worse
  const double k = 3.0, y0 = 0.5;
  const Extinction p{k, 1e-8, 1e-10};
  auto in_s = integrate(
      p, y0, 2.0, [&](double t) { return Extinction::exact(t, y0, k); }, true);
  auto in_y = integrate(
      p, y0, 2.0, [&](double t) { return Extinction::exact(t, y0, k); }, false);
  ASSERT_TRUE(in_s.ok && in_y.ok);
  EXPECT_EQ(in_s.steps, in_y.steps);
  EXPECT_LE(in_s.worst_dense, in_y.worst_dense);
}

TEST(ScalarRadau5, StopsWithAFailureStatusNeverANaNWhenTheRightHandSideTurnsNaN) {
  struct NaNAfterOne : Linear {
    double F(double t, double s) const { return t > 1.0 ? std::nan("") : Linear::F(t, s); }
  };
  const NaNAfterOne p{{-1.0, 1e-8, 1e-10}};
  ScalarRadau5<NaNAfterOne> R(p, 0.0, 1.0);
  ScalarRadau5<NaNAfterOne>::Step st{};
  auto status = ScalarRadau5<NaNAfterOne>::Status::ok;
  for (int i = 0; i < 100000 && status == ScalarRadau5<NaNAfterOne>::Status::ok && R.t() < 5.0; ++i)
    status = R.step(5.0, st);
  EXPECT_NE(status, ScalarRadau5<NaNAfterOne>::Status::ok);
  EXPECT_LE(R.t(), 1.0);
  EXPECT_TRUE(std::isfinite(R.y()));
}

}  // namespace
