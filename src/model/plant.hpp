#pragma once
// Strict-feedback plant, n = 2 (eq. 1):
//   x1' = f1(x1) + g1(x1) x2,   x2' = f2(x1, x2) + g2(x1, x2) u + d(t)
// Built in: the numerical example (Sec. 4.1) and the single-link arm (Sec. 4.2), their f_i, g_i
// from src/model/example_formulas.hpp; d = a1 sin(w1 t) + a2 cos(w2 t) (the arm: d/J).
// f1, g1 are templates so that alpha_1 can be differentiated in forward mode;
// df1, dg1 (their x1-derivatives) and d'(t) are given in closed form.
// `model` = what the controller believes; `truth` scales f_i, g_i by
// PlantParams::*_scale (multiplicative model mismatch, 1 = none).
// at_x1() and at_x2() give the same numbers as the separate functions (bit for bit) from one
// sine-cosine pair per coordinate: the closed loop evaluates them at every root-function
// and right-hand-side call, where separate sin and cos calls were a fifth of the run.
// PlantParams::sign_flips negates single terms of the numerical example's f_i, g_i: each
// formula is linear in (sin, cos), so f(sigma_s sin x, sigma_c cos x) is f with those terms
// negated; sigma = +1 multiplies exactly, so the printed signs give the same bits as before.
#include <cmath>

#include "src/core/dual.hpp"
#include "src/core/vector_trig.hpp"
#include "src/model/example_formulas.hpp"
#include "src/model/params.hpp"

namespace ftaudit::sim {

/// sin x and cos x of one argument by one call of glibc's sincos (GCC fuses separate sin
/// and cos calls only where it can prove errno unused, which it mostly cannot here).
/// glibc's sincos computes each result with the same code as sin and cos: the same numbers.
struct SinCos {
  double s, c;
};
inline SinCos sin_cos(double x) {
  SinCos q{};
  ::sincos(x, &q.s, &q.c);
  return q;
}

struct Plant {
  Example example = Example::numerical;
  PlantParams p;
  DisturbanceParams dist;
  double sf1 = 1.0, sg1 = 1.0, sf2 = 1.0, sg2 = 1.0;  // 1 for the model

  /// The sign of term k of the numerical example (PlantParams::sign_flips, bit k).
  double sign(int k) const { return (p.sign_flips >> k) & 1 ? -1.0 : 1.0; }
  enum Term { f1_sin, f1_cos, g1_sin, g1_cos, f2_sin, f2_cos, g2_sin, g2_cos };

  /// What the controller believes (no scaling).
  static Plant model(Example ex, const PlantParams& p, const DisturbanceParams& d) { return Plant{ex, p, d}; }
  /// The simulated plant: f_i, g_i scaled by PlantParams::*_scale.
  static Plant truth(Example ex, const PlantParams& p, const DisturbanceParams& d) {
    Plant pl{ex, p, d};
    pl.sf1 = p.f1_scale;
    pl.sg1 = p.g1_scale;
    pl.sf2 = p.f2_scale;
    pl.sg2 = p.g2_scale;
    return pl;
  }

  template <class T>
  T f1(const T& x1) const {
    using std::cos;
    using std::sin;
    if (example == Example::robot_arm) return T(0.0);
    return T(sf1) * formulas::f1_numerical<T>(T(sign(f1_sin)) * sin(x1), T(sign(f1_cos)) * cos(x1));
  }
  template <class T>
  T g1(const T& x1) const {
    using std::cos;
    using std::sin;
    if (example == Example::robot_arm) return T(sg1);
    return T(sg1) * formulas::g1_numerical<T>(T(sign(g1_sin)) * sin(x1), T(sign(g1_cos)) * cos(x1));
  }
  double df1(double x1) const { return at_x1(x1).df1; }
  double dg1(double x1) const { return at_x1(x1).dg1; }
  double f2(double x1, double x2) const { return at_x2(x1, x2).f2; }
  double g2(double x1, double x2) const { return at_x2(x1, x2).g2; }
  /// f1, g1 and their x1-derivatives at x1 (f1, g1 themselves also as the templates above,
  /// which the forward-mode checks differentiate).
  struct AtX1 {
    double f1, g1, df1, dg1;
  };
  AtX1 at_x1(double x1) const { return at_x1(example == Example::robot_arm ? SinCos{0.0, 1.0} : sin_cos(x1)); }
  /// The same from q = (sin x1, cos x1).
  AtX1 at_x1(SinCos q) const {
    if (example == Example::robot_arm) return {0.0, sg1, 0.0, 0.0};
    const double fs = sign(f1_sin), fc = sign(f1_cos), gs = sign(g1_sin), gc = sign(g1_cos);
    return {sf1 * formulas::f1_numerical(fs * q.s, fc * q.c), sg1 * formulas::g1_numerical(gs * q.s, gc * q.c),
            sf1 * (fs * q.c - 0.1 * (fc * q.s)), sg1 * (0.3 * (gs * q.c) - 0.5 * (gc * q.s))};
  }
  /// f2, g2 at (x1, x2).
  struct AtX2 {
    double f2, g2;
  };
  AtX2 at_x2(double x1, double x2) const {
    const bool arm = example == Example::robot_arm;  // the arm's f2 needs sin x1, the example's x2
    return at_x2(x2, arm ? sin_cos(x1) : SinCos{0.0, 1.0}, arm ? SinCos{0.0, 1.0} : sin_cos(x2));
  }
  /// The same from q1 = (sin x1, cos x1) and q2 = (sin x2, cos x2).
  AtX2 at_x2(double x2, SinCos q1, SinCos q2) const {
    if (example == Example::robot_arm)
      return {formulas::f2_arm(sf2, p.mgl, p.B, p.J, q1.s, x2), formulas::g2_arm<double>(sg2, p.J)};
    return {sf2 * formulas::fi_numerical(sign(f2_sin) * q2.s, sign(f2_cos) * q2.c),
            sg2 * formulas::gi_numerical(sign(g2_sin) * q2.s, sign(g2_cos) * q2.c)};
  }
  /// Partial derivatives of f2, g2 (for the CVODE Jacobian).
  double df2_dx1(double x1, double x2) const {
    (void)x2;
    return example == Example::robot_arm ? -sf2 * p.mgl * std::cos(x1) / p.J : 0.0;
  }
  double df2_dx2(double x1, double x2) const {
    (void)x1;
    return example == Example::robot_arm
               ? -sf2 * p.B / p.J
               : sf2 * (0.3 * (sign(f2_sin) * std::cos(x2)) - 0.2 * (sign(f2_cos) * std::sin(x2)));
  }
  double dg2_dx2(double x1, double x2) const {
    (void)x1;
    return example == Example::robot_arm
               ? 0.0
               : sg2 * (0.2 * (sign(g2_sin) * std::cos(x2)) - 0.4 * (sign(g2_cos) * std::sin(x2)));
  }
  /// Lumped disturbance entering x2' (d/J for the arm) and its time derivative.
  double d(double t) const { return d_of(std::sin(dist.w1 * t), std::cos(dist.w2 * t)); }
  /// d from sin(w1 t) and cos(w2 t).
  double d_of(double sin_w1t, double cos_w2t) const {
    const double raw = dist.a1 * sin_w1t + dist.a2 * cos_w2t;
    return example == Example::robot_arm ? raw / p.J : raw;
  }
  double ddot(double t) const {
    const double raw = dist.a1 * dist.w1 * std::cos(dist.w1 * t) - dist.a2 * dist.w2 * std::sin(dist.w2 * t);
    return example == Example::robot_arm ? raw / p.J : raw;
  }
  /// Bound max_t |d(t)| <= (|a1| + |a2|) (/J): used for bands only through the run's max.
};

/// Reference x_d = A sin(omega t); templated so that x_d' and x_d'' come by AD.
struct Reference {
  double A = 1.0, omega = 1.0;
  template <class T>
  T xd(const T& t) const {
    using std::sin;
    return T(A) * sin(T(omega) * t);
  }
  template <class T>
  T xd_dot(const T& t) const {
    using std::cos;
    return T(A * omega) * cos(T(omega) * t);
  }
  /// xd(Dual(t, 1)) and xd_dot(Dual(t, 1)) (the same numbers) from one sine-cosine pair.
  struct Jet {
    Dual xd, xd_dot;
  };
  Jet jet(double t) const { return jet(sin_cos(omega * t)); }
  /// The same from q = (sin omega t, cos omega t).
  Jet jet(SinCos q) const {
    const double Aw = A * omega;
    return {Dual(A * q.s, A * (q.c * omega)), Dual(Aw * q.c, Aw * (-q.s * omega))};
  }
};

/// sin and cos at one evaluation point (t, x1, x2): of omega t (the reference), x1, x2 (f_i,
/// g_i) and sin(w1 t), cos(w2 t) (the disturbance), by one sin_cos4 (src/core/vector_trig.hpp).
/// With TrigMath::libm every value is the one the separate functions compute, bit for bit.
struct TrigPoint {
  SinCos wt, x1, x2;
  double sin_w1t, cos_w2t;
  static TrigPoint at(const Reference& ref, const Plant& pl, double t, double x1, double x2, TrigMath m) {
    const double wt = ref.omega * t;
    const Trig4 r = sin_cos4({wt, x1, x2, pl.dist.w1 * t}, {wt, x1, x2, pl.dist.w2 * t}, m);
    return {{r.s[0], r.c[0]}, {r.s[1], r.c[1]}, {r.s[2], r.c[2]}, r.s[3], r.c[3]};
  }
};

}  // namespace ftaudit::sim
