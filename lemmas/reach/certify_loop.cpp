// The sampled closed loop of the numerical example, enclosed; see certify_loop.hpp.
#include "lemmas/reach/certify_loop.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "lemmas/reach/lohner.hpp"
#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/model/example_formulas.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::lemmas::reach {
namespace {

using I = Interval;
using G1 = Grad<1>;

/// A scenario double p as hull(p, its shortest decimal): the simulator's and the paper's value.
I enc(double p) {
  return ia::hull(I(p), ia::enclose_decimal(format_lossless(p)));
}
/// A frequency c pi (the paper's 0.4 pi, 0.7 pi) with the simulator's double for it.
I enc_freq(double w, const char* c) {
  return ia::hull(enc(w), ia::enclose_decimal(c) * ia::pi());
}

/// The parameters, enclosed (a plain record).
struct Params {
  I a1, a2, w1, w2, ka1, kb1, ka2, kb2, k11, k12, k21, k22, v, w;
  I kd, c1, c2, iota, varsigma, kappa, rho, h, lambda1, lambda2, lambda3, lambda4, eps, Phi, Ts;
  sim::TriggerMode mode;
};

Params make_params(const sim::Scenario& s) {
  const auto& c = s.control;
  const auto& b = s.barrier;
  const auto& ob = s.observer;
  const auto& tr = s.trigger;
  return {enc(s.disturbance.a1),
          enc(s.disturbance.a2),
          enc_freq(s.disturbance.w1, "0.4"),
          enc_freq(s.disturbance.w2, "0.7"),
          enc(b.ka1),
          enc(b.kb1),
          enc(b.ka2),
          enc(b.kb2),
          enc(c.k11),
          enc(c.k12),
          enc(c.k21),
          enc(c.k22),
          enc(c.v),
          enc(c.w),
          enc(ob.kd),
          enc(ob.c1),
          enc(ob.c2),
          enc(ob.iota),
          enc(ob.varsigma),
          enc(tr.kappa),
          enc(tr.rho),
          enc(tr.h),
          enc(tr.lambda1),
          enc(tr.lambda2),
          enc(tr.lambda3),
          enc(tr.lambda4),
          enc(tr.epsilon),
          enc(tr.Phi),
          enc(s.sim.Ts),
          tr.mode};
}

/// The plant of Sec. 4.1 with u held (a state with u' = 0): the simulator's f_i, g_i templates.
struct PlantRhs {
  const Params* p;
  template <class T>
  std::array<T, 3> operator()(const T& t, const std::array<T, 3>& x) const {
    using std::cos;
    using std::sin;
    const T s1 = sin(x[0]), c1 = cos(x[0]), s2 = sin(x[1]), c2 = cos(x[1]);
    const T f1 = sim::formulas::f1_numerical<T>(s1, c1), g1 = sim::formulas::g1_numerical<T>(s1, c1);
    const T f2 = sim::formulas::fi_numerical<T>(s2, c2), g2 = sim::formulas::gi_numerical<T>(s2, c2);
    const T d = T(p->a1) * sin(T(p->w1) * t) + T(p->a2) * cos(T(p->w2) * t);
    return {f1 + g1 * x[1], f2 + g2 * x[2] + d, T(0.0)};
  }
};

// ---- the control law on S = Interval (values over a box) or Grad<3> (and their gradients in
// (x1, x2, u)); time derivatives along the flow by first-order Taylor series over S ----
template <class S>
using TS = Taylor<S>;
using G3 = Grad<3>;

bool same(const I& a, const I& b) {
  return a.lower() == b.lower() && a.upper() == b.upper();
}
/// Omega of eq. 31 (r = 1): 1 / (k^2 - e^2) with k = kb for e > 0, ka for e <= 0; where the sign of
/// e is undecided, the common formula if ka = kb, else the hull of both (values only).
template <class S>
TS<S> omega(const TS<S>& e, const I& ka, const I& kb) {
  const TS<S> e2 = e * e;
  const I& ev = coef::val(e[0]);
  auto with = [&](const I& k) { return TS<S>(1.0) / (TS<S>(S(k * k)) - e2); };
  if (ev.lower() > 0.0) return with(kb);
  if (ev.upper() <= 0.0 || same(ka, kb)) return with(ka);
  if constexpr (std::is_same_v<S, I>) {
    if (e.order() == 0) return TS<S>(ia::hull(with(ka)[0], with(kb)[0]));
  }
  throw std::domain_error("Omega: the side of e is undecided");
}
/// alpha_1 of eq. 32 (r = 1) at x1 with x_d, x_d' (series in time: coefficient 1 is alpha_1').
template <class S>
TS<S> alpha1(const Params& P, const TS<S>& x1, const TS<S>& xd, const TS<S>& xd_dot) {
  using T = TS<S>;
  const T s = sin(x1), c = cos(x1);
  const T f1 = sim::formulas::f1_numerical<T>(s, c), g1 = sim::formulas::g1_numerical<T>(s, c);
  const T e1 = x1 - xd;
  const T Om = omega(e1, P.ka1, P.kb1);
  const I half = ia::enclose_ratio(1, 2);
  const T N = -(T(S(P.k11)) * pow(Om, (P.v - I(1.0)) * half) * sig_pow(e1, P.v) +
                T(S(P.k12)) * pow(Om, (P.w - I(1.0)) * half) * sig_pow(e1, P.w)) -
              T(S(half)) * g1 * e1 - f1 + xd_dot;
  return N / g1;
}

/// The controller at a sample over the state (x1, x2) in S, with d_hat and the held u.
template <class S>
struct Law {
  S e1, e2, ubar, e2dot;
};
template <class S>
Law<S> law_at(const Params& P, const I& t, const S& x1, const S& x2, const S& u, const I& dhat) {
  using T = TS<S>;
  const S sx1 = coef::sin(x1), cx1 = coef::cos(x1), sx2 = coef::sin(x2), cx2 = coef::cos(x2);
  const S f1 = sim::formulas::f1_numerical<S>(sx1, cx1), g1 = sim::formulas::g1_numerical<S>(sx1, cx1);
  const S f2 = sim::formulas::fi_numerical<S>(sx2, cx2), g2 = sim::formulas::gi_numerical<S>(sx2, cx2);
  const T tt = T::variable(1, S(t));
  T x1t = T::constant(1, x1);
  x1t[1] = f1 + g1 * x2;                            // x1' along the model's flow
  const T a = alpha1<S>(P, x1t, sin(tt), cos(tt));  // x_d = sin t (A = omega = 1)
  Law<S> L{x1 - S(ia::sin(t)), x2 - a[0], S(0.0), S(0.0)};
  const T e2(L.e2), Om2 = omega(e2, P.ka2, P.kb2), Om1 = omega(T(L.e1), P.ka1, P.kb1);
  const I half = ia::enclose_ratio(1, 2);
  const T N = -(T(S(P.k21)) * pow(Om2, (P.v - I(1.0)) * half) * sig_pow(e2, P.v) +
                T(S(P.k22)) * pow(Om2, (P.w - I(1.0)) * half) * sig_pow(e2, P.w)) -
              T(f2) + T(a[1]) - T(S(half)) * Om1 * T(g1) * e2 / Om2 - T(S(dhat));
  L.ubar = N[0] / g2;
  L.e2dot = f2 + g2 * u + S(dhat) - a[1];
  return L;
}

/// rho, h of eqs. 48-49 (aetm) over every case the enclosures leave possible; fixed: constants.
struct Thresholds {
  I rho, h;
};
Thresholds thresholds(const Params& P, const Law<I>& L) {
  if (P.mode != sim::TriggerMode::aetm) return {P.rho, P.h};
  I delta = L.e2dot;  // Delta = d|e2|/dt = sign(e2) e2' (0 at e2 = 0)
  if (L.e2.upper() < 0.0)
    delta = -L.e2dot;
  else if (!(L.e2.lower() > 0.0))
    delta = ia::hull(ia::hull(L.e2dot, -L.e2dot), I(0.0));
  bool first = true;
  I scale(1.0);
  auto add = [&](const I& f) {
    scale = first ? f : ia::hull(scale, f);
    first = false;
  };
  if (delta.upper() > 0.0) add(P.eps);
  if (delta.lower() < 0.0) add(I(1.0) / P.eps);
  if (ia::zero_in(delta)) add(I(1.0));
  const I mag = ia::abs(L.e2);
  const bool far = mag.upper() > P.Phi.lower(), near = !(mag.lower() > P.Phi.upper());
  const I l_rho = far && near ? ia::hull(P.lambda1, P.lambda2) : (far ? P.lambda1 : P.lambda2);
  const I l_h = far && near ? ia::hull(P.lambda3, P.lambda4) : (far ? P.lambda3 : P.lambda4);
  return {l_rho * scale, l_h * scale};
}
/// varpi of eq. 47 (r = 1).
template <class S>
S varpi(const Params& P, const S& e2, const S& ubar, const I& rho) {
  const I one_minus = I(1.0) - rho;
  const S th = coef::tanh(e2 * ubar / S(P.kappa));
  return -S(I(1.0) + rho) * (ubar * th + e2 / S(I(2.0) * one_minus * one_minus));
}

// ---- the literal FTDO's error, between a sub- and a super-solution ----
I phi(const Params& P, const I& y) {
  return P.c1 * ia::sig_pow(y, P.iota) + P.c2 * ia::sig_pow(y, P.varsigma);
}
I ddot(const Params& P, const I& t) {
  return P.a1 * P.w1 * ia::cos(P.w1 * t) - P.a2 * P.w2 * ia::sin(P.w2 * t);
}
/// q(y) = y - y0 - h D + h kd phi(y), increasing in y; its enclosure at the point y.
I q_at(const Params& P, double y, double y0, double D, const I& h) {
  return I(y) - I(y0) - h * I(D) + h * P.kd * phi(P, I(y));
}
/// Backward-Euler bound: the smallest double yy with q(yy) >= 0 (upper = true) or the largest with
/// q(yy) <= 0 (upper = false) that the bisection and the interval check find.
double be_bound(const Params& P, double y0, double D, const I& h, bool upper) {
  // the root by bisection in plain doubles (only a candidate: it is checked in intervals below)
  const double hm = ia::median(h), kd = ia::median(P.kd), c1 = ia::median(P.c1), c2 = ia::median(P.c2);
  const double io = ia::median(P.iota), vs = ia::median(P.varsigma);
  auto q = [&](double y) {
    const double m = std::fabs(y), sg = y > 0.0 ? 1.0 : (y < 0.0 ? -1.0 : 0.0);
    return y - y0 - hm * D + hm * kd * sg * (c1 * std::pow(m, io) + c2 * std::pow(m, vs));
  };
  double lo = y0 - 1.0, hi = y0 + 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m = lo + (hi - lo) / 2;
    if (m == lo || m == hi) break;
    (q(m) < 0.0 ? lo : hi) = m;
  }
  double y = upper ? hi : lo, step = 1e-16 * (1.0 + std::abs(y));
  for (int i = 0; i < 100; ++i) {
    const I qi = q_at(P, y, y0, D, h);
    if (upper ? qi.lower() >= 0.0 : qi.upper() <= 0.0) return y;
    y += upper ? step : -step;
    step *= 2;
  }
  return upper ? y0 + 1.0 : y0 - 1.0;  // unreachable in practice; still a bound by monotonicity
}
/// A bound of the equilibrium y* of z' = Dv - kd phi(z) (phi(y*) = Dv / kd, phi increasing): a double
/// y with phi(y) <= Dv / kd (lower = true: y <= y*) or >= (lower = false: y >= y*) for every parameter
/// value, found by bisection in doubles and checked in intervals.
double equilibrium_bound(const Params& P, double Dv, bool lower) {
  const I c = I(Dv) / P.kd;
  const double cm = ia::median(c), c1 = ia::median(P.c1), c2 = ia::median(P.c2);
  const double io = ia::median(P.iota), vs = ia::median(P.varsigma);
  auto f = [&](double y) {
    const double m = std::fabs(y), sg = y > 0.0 ? 1.0 : (y < 0.0 ? -1.0 : 0.0);
    return sg * (c1 * std::pow(m, io) + c2 * std::pow(m, vs)) - cm;
  };
  double lo = -1.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m = lo + (hi - lo) / 2;
    if (m == lo || m == hi) break;
    (f(m) < 0.0 ? lo : hi) = m;
  }
  double y = lower ? lo : hi, step = 1e-300;
  for (int i = 0; i < 2000; ++i) {
    const I v = phi(P, I(y));
    if (lower ? v.upper() <= c.lower() : v.lower() >= c.upper()) return y;
    const double d = std::max(step, 1e-16 * std::fabs(y));
    y += lower ? -d : d;
    step = 2 * d;
  }
  return lower ? -HUGE_VAL : HUGE_VAL;
}
/// phi'(y) = c1 iota |y|^{iota-1} + c2 varsigma |y|^{varsigma-1} over Y (0 not in Y).
I dphi(const Params& P, const I& y) {
  const I m = ia::abs(y);
  return P.c1 * P.iota * ia::pow(m, P.iota - I(1.0)) + P.c2 * P.varsigma * ia::pow(m, P.varsigma - I(1.0));
}
/// d~ at t + h from d~(t) in y. Comparison: d~' <= Dhi - kd phi(d~) =: G(d~) (G non-increasing),
/// so d~ stays below the solution z of z' = G(z), z(0) = b = y_hi (the standard argument: where
/// d~ > z, (d~ - z)' <= G(d~) - G(z) <= 0). z is monotone (scalar, autonomous) and
/// z(s) in Y = hull(b, b + h G(b)) on [0, h] (G(z(s)) lies between G(b) and G(z(h))). Bounds of z(h):
///  * z(h) <= b + h max(0, G(b)); where G(b) <= 0, also z(h) <= the backward-Euler value (G(z(s)) <=
///    G(z(h)) gives q(z(h)) <= 0 for the increasing q of q_at);
///  * z(h) = b + h G(b) + h^2/2 z''(xi), z'' = G'(z) G(z) = -kd phi'(z) G(z) enclosed over Y, where 0
///    is not in Y (phi' is unbounded at 0);
///  * z(h) <= max(b, y*), y* the equilibrium G(y*) = 0: a monotone scalar solution does not cross it.
/// The lower bound is the mirror image with Dlo (a sub-solution from y_lo).
I observer_step(const Params& P, const I& y, const I& t, const I& h) {
  const I D = ddot(P, t + I(0.0, h.upper()));
  const I half_h2 = h * h * ia::enclose_ratio(1, 2);
  auto G = [&](double Dv, const I& z) { return I(Dv) - P.kd * phi(P, z); };
  auto second_order = [&](double y0, double Dv, const I& G0) {  // enclosure of z(h), or hull(R)
    const I Y = ia::hull(I(y0), I(y0) + h * G0);
    if (ia::zero_in(Y)) return I(-HUGE_VAL, HUGE_VAL);
    return I(y0) + h * G0 + half_h2 * (-P.kd * dphi(P, Y) * G(Dv, Y));
  };
  const double b = y.upper(), a = y.lower();
  const I Gb = G(D.upper(), I(b)), Ga = G(D.lower(), I(a));
  double up = (I(b) + h * I(std::max(0.0, Gb.upper()))).upper();
  const I zb = second_order(b, D.upper(), Gb);
  if (Gb.upper() <= 0.0) up = std::min(up, be_bound(P, b, D.upper(), h, true));
  up = std::min(up, zb.upper());
  up = std::min(up, std::max(b, equilibrium_bound(P, D.upper(), false)));  // z never crosses y*
  double lo = (I(a) + h * I(std::min(0.0, Ga.lower()))).lower();
  const I za = second_order(a, D.lower(), Ga);
  if (Ga.lower() >= 0.0) lo = std::max(lo, be_bound(P, a, D.lower(), h, false));
  lo = std::max(lo, za.lower());
  lo = std::max(lo, std::min(a, equilibrium_bound(P, D.lower(), true)));
  return I(lo, up);
}

/// Mean-value forms at a sample over the Lohner set x = c + A r (c its centre): with g = varpi or
/// the trigger condition, g(x) in g(c) + ([Dg](X) A) [r] (rho, h: the hulls possible over X, the
/// same at c and over X, so the form holds for each of their values). The condition
/// |varpi - u| - (rho |u| + h) is differentiable where the signs of varpi - u and u are decided.
/// ok = false where the gradient does not exist (the sign of e2 undecided: sig^{0.7} at 0).
struct MeanValue {
  bool ok = false, cond_ok = false;
  I cond{0.0}, varpi_c{0.0};
  std::array<I, 3> varpi_row{};  // [D varpi](X) A
};
MeanValue mean_value(const Params& P, const I& t, const LohnerSet<3>& set, const IVec<3>& X, const I& dhat,
                     const Thresholds& th) {
  MeanValue mv;
  try {
    const Law<G3> Lg = law_at<G3>(P, t, G3::seed(X[0], 0), G3::seed(X[1], 1), G3::seed(X[2], 2), dhat);
    const G3 vg = varpi<G3>(P, Lg.e2, Lg.ubar, th.rho);
    const I c0(set.u[0]), c1(set.u[1]), c2(set.u[2]);
    const Law<I> Lc = law_at<I>(P, t, c0, c1, c2, dhat);
    mv.varpi_c = varpi<I>(P, Lc.e2, Lc.ubar, th.rho);
    for (int j = 0; j < 3; ++j) {
      I acc(0.0);
      for (int i = 0; i < 3; ++i) acc += vg.d[i] * I(set.A(i, j));
      mv.varpi_row[j] = acc;
    }
    mv.ok = true;
    const I diff = vg.v - X[2];
    const bool s1_ok = diff.lower() > 0.0 || diff.upper()<0.0, s2_ok = X[2].lower()> 0.0 || X[2].upper() < 0.0;
    if (s1_ok && s2_ok) {
      const I s1(diff.lower() > 0.0 ? 1.0 : -1.0), s2(X[2].lower() > 0.0 ? 1.0 : -1.0);
      I cond = s1 * (mv.varpi_c - c2) - th.rho * s2 * c2 - th.h;
      std::array<I, 3> grad{};
      for (int i = 0; i < 3; ++i) grad[i] = s1 * vg.d[i];
      grad[2] = grad[2] - s1 - th.rho * s2;
      for (int j = 0; j < 3; ++j) {
        I acc(0.0);
        for (int i = 0; i < 3; ++i) acc += grad[i] * I(set.A(i, j));
        cond += acc * set.r[j];
      }
      mv.cond = cond;
      mv.cond_ok = true;
    }
  } catch (const std::domain_error&) {
    mv.ok = false;
  }
  return mv;
}

/// The event's reset (x1, x2, u) -> (x1, x2, varpi(x1, x2, u)) on the Lohner set in mean-value form,
/// re-wrapped by Lohner's QR step so that u keeps its correlation with the state. False (set
/// unchanged) where the mean-value form is not available or no tighter than the plain box.
bool reset(LohnerSet<3>& set, const MeanValue& mv, const I& vp) {
  if (!mv.ok) return false;
  IVec<3> z{I(set.u[0]), I(set.u[1]), mv.varpi_c};
  typename Lohner<3>::IMat M{};
  for (int j = 0; j < 3; ++j) {
    M[0][j] = I(set.A(0, j));
    M[1][j] = I(set.A(1, j));
    M[2][j] = mv.varpi_row[j];
  }
  IVec<3> hull;
  LohnerSet<3> next = set;
  if (!Lohner<3>::rewrap(next, z, M, hull)) return false;
  if (!(ia::width(hull[2]) < ia::width(vp))) return false;
  set = next;
  return true;
}

double max_width(const IVec<3>& x) {
  return std::max(ia::width(x[0]), ia::width(x[1]));
}

}  // namespace

CertifyResult certify_numerical(const CertifyOptions& o) {
  sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  s.trigger.mode = o.trigger;
  const Params P = make_params(s);
  const PlantRhs rhs{&P};
  LohnerOptions lo;
  lo.order = o.order;
  const Lohner<3> lohner(lo);
  auto set = LohnerSet<3>::box({enc(s.init.x1), enc(s.init.x2), I(0.0)});         // u = 0 before t = 0
  I dtilde = P.a2 * ia::cos(I(0.0)) + P.a1 * ia::sin(I(0.0)) - enc(s.init.dhat);  // d(0) - d_hat(0)
  const long K = static_cast<long>(std::ceil(o.t_end / s.sim.Ts - 1e-9));
  const I hs = P.Ts / I(static_cast<double>(o.substeps));
  const I ho = P.Ts / I(static_cast<double>(o.observer_substeps));
  CertifyResult R;
  R.min_margin_e1 = R.min_margin_e2 = HUGE_VAL;
  auto stop = [&](long k, const char* cause, const std::string& detail) {
    R.stop_sample = k;
    R.stop_t = ia::median(I(static_cast<double>(k)) * P.Ts);
    R.stop_cause = cause;
    R.stop_detail = detail;
  };
  for (long k = 0; k < K; ++k) {
    const I t = I(static_cast<double>(k)) * P.Ts;
    IVec<3> X = set.hull();
    R.max_width_x = std::max(R.max_width_x, max_width(X));
    if (max_width(X) > o.max_width) {
      stop(k, "width_blow_up",
           "state enclosure wider than max_width " + ia::to_string(X[0]) + ", " + ia::to_string(X[1]));
      break;
    }
    const I dhat = P.a1 * ia::sin(P.w1 * t) + P.a2 * ia::cos(P.w2 * t) - dtilde;
    const I e1 = X[0] - ia::sin(t);
    if (ia::zero_in(e1)) {
      stop(k, "e1_contains_zero", "e1 in " + ia::to_string(e1) + ": alpha_1' is unbounded at e1 = 0");
      break;
    }
    const Law<I> L = law_at<I>(P, t, X[0], X[1], X[2], dhat);
    const Thresholds th = thresholds(P, L);
    const I vp = varpi<I>(P, L.e2, L.ubar, th.rho);
    I cond = ia::abs(vp - X[2]) - (th.rho * ia::abs(X[2]) + th.h);
    const MeanValue mv = mean_value(P, t, set, X, dhat, th);
    if (mv.cond_ok && boost::numeric::overlap(cond, mv.cond)) cond = ia::intersect(cond, mv.cond);
    const bool fire = k == 0 || cond.lower() >= 0.0;
    if (!fire && !(cond.upper() < 0.0)) {
      R.stop_condition = cond;
      stop(k, "undecided_trigger", "trigger condition in " + ia::to_string(cond));
      break;
    }
    R.tube.push_back({k, X[0], X[1], X[2], dtilde});
    if (fire) {
      if (!reset(set, mv, vp)) set = LohnerSet<3>::box({X[0], X[1], vp});
      R.events.push_back({k, ia::median(t), set.hull()[2]});
    }
    bool ok = true;
    for (int i = 0; i < o.substeps && ok; ++i) {
      const I ti = t + I(static_cast<double>(i)) * hs;
      const auto st = lohner.step(rhs, set, ti, hs);
      if (!st.ok) {
        stop(k, "integrator_failed", "a-priori enclosure not verified");
        ok = false;
        break;
      }
      const I T = ti + I(0.0, hs.upper());
      const I e1w = st.whole[0] - ia::sin(T);
      const I m1 = ia::min(P.kb1 - e1w, e1w + P.ka1);
      const I a = alpha1<I>(P, TS<I>(st.whole[0]), TS<I>(ia::sin(T)), TS<I>(ia::cos(T)))[0];
      const I e2w = st.whole[1] - a;
      const I m2 = ia::min(P.kb2 - e2w, e2w + P.ka2);
      R.min_margin_e1 = std::min(R.min_margin_e1, m1.lower());
      R.min_margin_e2 = std::min(R.min_margin_e2, m2.lower());
      if (!(m1.lower() > 0.0) || !(m2.lower() > 0.0)) {
        const bool violated = m1.upper() < 0.0 || m2.upper() < 0.0;
        stop(k, violated ? "barrier_violated" : "barrier_margin_undecided",
             "e1 margin " + ia::to_string(m1) + ", e2 margin " + ia::to_string(m2));
        ok = false;
      }
    }
    if (!ok) break;
    for (int j = 0; j < o.observer_substeps; ++j)
      dtilde = observer_step(P, dtilde, t + I(static_cast<double>(j)) * ho, ho);
    R.samples = k + 1;
    R.horizon = (I(static_cast<double>(k + 1)) * P.Ts).lower();
    const IVec<3> Y = set.hull();
    R.x1 = Y[0];
    R.x2 = Y[1];
    R.u = Y[2];
    R.dtilde = dtilde;
  }
  R.reached_t_end = R.stop_cause.empty();
  if (R.reached_t_end) R.horizon = o.t_end;
  return R;
}

}  // namespace ftaudit::lemmas::reach
