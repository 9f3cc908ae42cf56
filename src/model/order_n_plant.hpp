#pragma once
// Strict-feedback plants of order n (eq. 1):
//   x_i' = f_i(x_1..x_i) + g_i(x_1..x_i) x_{i+1}   (i < n),
//   x_n' = f_n(x_1..x_n) + g_n(x_1..x_n) u + d(t),
// generic over the number type (double, Jet, ...), the f_i, g_i from src/model/example_formulas.hpp
// (the same code as the plant of order 2). Examples:
//  - chain (order n = 2..6, in the style of Sec. 4.1): the numerical example's f_1, g_1, and its
//    f_2, g_2 for every step i >= 2 on x_i (g_1 >= 0.417, g_i >= 0.552), so that the chain of
//    order 2 is the numerical example of Sec. 4.1;
//  - motor_arm (n = 3, MotorArmParams): x1 = q, x2 = q', x3 = I, u = V;  f1 = 0, g1 = 1;
//  - numerical and robot_arm (n = 2) as in src/model/plant.hpp (for cross-checks).
// d(t) = a1 sin(w1 t) + a2 cos(w2 t) enters the last state (the arm of Sec. 4.2: d/J; the motor:
// d/L, a voltage disturbance). `truth` scales f_1, g_1 by plant.f1_scale, g1_scale and f_i, g_i
// (i >= 2) by plant.f2_scale, g2_scale (multiplicative model mismatch, 1 = none).
#include <cmath>
#include <utility>

#include "src/core/sincos.hpp"
#include "src/model/example_formulas.hpp"
#include "src/model/params.hpp"

namespace ftaudit::sim {

struct OrderNPlant {
  Example example = Example::chain;
  int n = 2;
  PlantParams p;
  DisturbanceParams dist;
  double sf1 = 1.0, sg1 = 1.0, sf = 1.0, sg = 1.0;  // truth's scales (1 for the model)

  static int order_of(Example ex, const PlantParams& p) {
    switch (ex) {
      case Example::numerical:
      case Example::robot_arm:
        return 2;
      case Example::motor_arm:
        return 3;
      case Example::chain:
        return p.n;
    }
    return p.n;
  }
  static OrderNPlant model(Example ex, const PlantParams& p, const DisturbanceParams& d) {
    return OrderNPlant{ex, order_of(ex, p), p, d};
  }
  static OrderNPlant truth(Example ex, const PlantParams& p, const DisturbanceParams& d) {
    OrderNPlant pl = model(ex, p, d);
    pl.sf1 = p.f1_scale;
    pl.sg1 = p.g1_scale;
    pl.sf = p.f2_scale;
    pl.sg = p.g2_scale;
    return pl;
  }

  /// (f_i(x_1..x_i), g_i(x_1..x_i)), i = 1..n (x[0] = x_1), from one sin_cos of the coordinate
  /// they read.
  template <class T>
  std::pair<T, T> fg(int i, const T* x) const {
    const double s = i == 1 ? sf1 : sf, sgi = i == 1 ? sg1 : sg;
    switch (example) {
      case Example::robot_arm:
        if (i == 1) return {T(0.0), T(sgi)};
        return {formulas::f2_arm<T>(s, p.mgl, p.B, p.J, sincos_of(x[0]).first, x[1]), formulas::g2_arm<T>(sgi, p.J)};
      case Example::motor_arm:
        if (i == 1) return {T(0.0), T(sgi)};
        if (i == 2)
          return {formulas::f2_arm<T>(s, p.motor.N, p.motor.B, p.motor.M, sincos_of(x[0]).first, x[1]),
                  formulas::g2_arm<T>(sgi, p.motor.M)};
        return {T(-s) * (T(p.motor.R) * x[2] + T(p.motor.KB) * x[1]) / T(p.motor.L),
                formulas::g2_arm<T>(sgi, p.motor.L)};
      case Example::numerical:
      case Example::chain: {
        const auto [sn, cs] = sincos_of(x[i - 1]);
        if (i == 1) return {T(s) * formulas::f1_numerical<T>(sn, cs), T(sgi) * formulas::g1_numerical<T>(sn, cs)};
        return {T(s) * formulas::fi_numerical<T>(sn, cs), T(sgi) * formulas::gi_numerical<T>(sn, cs)};
      }
    }
    return {T(0.0), T(1.0)};
  }
  /// f_i alone (fg's first).
  template <class T>
  T f(int i, const T* x) const {
    return fg(i, x).first;
  }
  /// g_i alone (fg's second).
  template <class T>
  T g(int i, const T* x) const {
    return fg(i, x).second;
  }
  /// The disturbance entering x_n' and its time derivative.
  double d(double t) const { return scale_d() * (dist.a1 * std::sin(dist.w1 * t) + dist.a2 * std::cos(dist.w2 * t)); }
  double ddot(double t) const {
    return scale_d() * (dist.a1 * dist.w1 * std::cos(dist.w1 * t) - dist.a2 * dist.w2 * std::sin(dist.w2 * t));
  }
  double scale_d() const {
    if (example == Example::robot_arm) return 1.0 / p.J;
    if (example == Example::motor_arm) return 1.0 / p.motor.L;
    return 1.0;
  }
};

}  // namespace ftaudit::sim
