#pragma once
// The plant of the certified sampled loop (lemmas/reach/certify_loop.hpp), enclosed: the
// numerical example (Sec. 4.1) and the single-link arm (Sec. 4.2) of eq. 1 with n = 2, written
// once by the simulator's templates (src/model/example_formulas.hpp, as src/model/plant.hpp calls
// them) and instantiated on the enclosures' coefficient types. Every parameter is an interval
// that contains the scenario's double and the decimal it was typed as (enc); the disturbance's
// frequencies 0.4 pi, 0.7 pi contain pi itself (enc_freq). What these functions enclose:
//   PlantRhs     the true plant's right-hand side with u held (x = (x1, x2, u), u' = 0) over any
//                box of x and t, for every parameter value in its enclosure;
//   dist, ddot   the lumped disturbance d(t) (numerical) or d(t) / J (arm), and its derivative.
#include <array>

#include "lemmas/reach/taylor.hpp"
#include "src/model/example_formulas.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::lemmas::reach::closed_loop {

using I = Interval;

/// A scenario double p as hull(p, its shortest decimal): the simulator's and the paper's value.
I enc(double p);
/// A frequency c pi (the paper's 0.4 pi, 0.7 pi) with the simulator's double for it, where w is
/// that double (the default scenario's); any other w as itself.
I enc_freq(double w, double w_default, const char* c);

/// The example's plant (eq. 1, n = 2) by the simulator's templates (src/model/example_formulas.hpp,
/// as src/model/plant.hpp calls them), on the coefficient types T of the enclosures, with the
/// parameters enclosed: the numerical example (Sec. 4.1) or the single-link arm (Sec. 4.2). With
/// a scale s (PlantParams::*_scale: the truth's mismatch; 1 for the controller's model) each
/// f_i, g_i is s times the formula (the arm's inside f2_arm, g2_arm). The lumped disturbance
/// is d (numerical) or d / J (the arm).
struct PlantFormulas {
  sim::Example example = sim::Example::numerical;
  I J{1.0}, B{0.0}, mgl{0.0};  // the arm's
  bool arm() const { return example == sim::Example::robot_arm; }
  /// s x, and x itself where s is the point 1 (the model: the same enclosure as before scaling).
  template <class T>
  static T scaled(const I& s, const T& x) {
    if (s.lower() == 1.0 && s.upper() == 1.0) return x;
    return T(s) * x;
  }
  /// f1, g1 from sin x1, cos x1.
  template <class T>
  T f1(const I& scale, const T& s1, const T& c1) const {
    if (arm()) return T(0.0);
    return scaled(scale, sim::formulas::f1_numerical<T>(s1, c1));
  }
  template <class T>
  T g1(const I& scale, const T& s1, const T& c1) const {
    if (arm()) return T(scale);
    return scaled(scale, sim::formulas::g1_numerical<T>(s1, c1));
  }
  /// f2, g2 from sin x1, x2, sin x2, cos x2.
  template <class T>
  T f2(const I& scale, const T& s1, const T& x2, const T& s2, const T& c2) const {
    if (arm()) return sim::formulas::f2_arm<T, I>(scale, mgl, B, J, s1, x2);
    return scaled(scale, sim::formulas::fi_numerical<T>(s2, c2));
  }
  template <class T>
  T g2(const I& scale, const T& s2, const T& c2) const {
    if (arm()) return sim::formulas::g2_arm<T, I>(scale, J);
    return scaled(scale, sim::formulas::gi_numerical<T>(s2, c2));
  }
  /// The lumped disturbance from d = a1 sin(w1 t) + a2 cos(w2 t) (or its derivative).
  template <class T>
  T lumped(const T& raw) const {
    if (arm()) return raw / T(J);
    return raw;
  }
};

/// The parameters, enclosed (a plain record).
struct Params {
  PlantFormulas plant;
  I sf1, sg1, sf2, sg2;  // the truth's scales (the model's are 1)
  I a1, a2, w1, w2, ka1, kb1, ka2, kb2, k11, k12, k21, k22, v, w;
  I kd, c1, c2, iota, varsigma, kappa, rho, h, lambda1, lambda2, lambda3, lambda4, eps, Phi, Ts;
  sim::TriggerMode mode;
};

/// The scenario's parameters, enclosed.
Params make_params(const sim::Scenario& s);

/// The true plant with u held (a state with u' = 0): the simulator's f_i, g_i templates, scaled.
struct PlantRhs {
  const Params* p;
  template <class T>
  std::array<T, 3> operator()(const T& t, const std::array<T, 3>& x) const {
    using std::cos;
    using std::sin;
    const PlantFormulas& pl = p->plant;
    const T s1 = sin(x[0]);
    const T c1 = pl.arm() ? T(0.0) : cos(x[0]);
    const T s2 = pl.arm() ? T(0.0) : sin(x[1]), c2 = pl.arm() ? T(0.0) : cos(x[1]);
    const T f1 = pl.f1<T>(p->sf1, s1, c1), g1 = pl.g1<T>(p->sg1, s1, c1);
    const T f2 = pl.f2<T>(p->sf2, s1, x[1], s2, c2), g2 = pl.g2<T>(p->sg2, s2, c2);
    const T d = pl.lumped(T(p->a1) * sin(T(p->w1) * t) + T(p->a2) * cos(T(p->w2) * t));
    return {f1 + g1 * x[1], f2 + g2 * x[2] + d, T(0.0)};
  }
};

/// The lumped disturbance at t.
I dist(const Params& P, const I& t);
/// Its derivative at t.
I ddot(const Params& P, const I& t);

}  // namespace ftaudit::lemmas::reach::closed_loop
