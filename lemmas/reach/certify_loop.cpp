// The sampled closed loop of the numerical example, enclosed; see certify_loop.hpp.
#include "lemmas/reach/certify_loop.hpp"

#include <cmath>
#include <string>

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
  return {enc(s.disturbance.a1), enc(s.disturbance.a2), enc_freq(s.disturbance.w1, "0.4"),
          enc_freq(s.disturbance.w2, "0.7"), enc(b.ka1), enc(b.kb1), enc(b.ka2), enc(b.kb2),
          enc(c.k11), enc(c.k12), enc(c.k21), enc(c.k22), enc(c.v), enc(c.w),
          enc(ob.kd), enc(ob.c1), enc(ob.c2), enc(ob.iota), enc(ob.varsigma), enc(tr.kappa), enc(tr.rho),
          enc(tr.h), enc(tr.lambda1), enc(tr.lambda2), enc(tr.lambda3), enc(tr.lambda4), enc(tr.epsilon),
          enc(tr.Phi), enc(s.sim.Ts), tr.mode};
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

// ---- interval helpers on Interval and Grad<1> ----
const I& val(const I& x) { return x; }
const I& val(const G1& x) { return x.v; }
I ppow(const I& x, const I& p) { return ia::pow(x, p); }
G1 ppow(const G1& x, const I& p) { return x.chain(ia::pow(x.v, p), p * ia::pow(x.v, p - I(1.0))); }
I sigpow(const I& x, const I& p) { return ia::sig_pow(x, p); }
G1 sigpow(const G1& x, const I& p) {  // 0 not in x (checked by the caller)
  return x.chain(ia::sig_pow(x.v, p), p * ia::pow(ia::abs(x.v), p - I(1.0)));
}
/// Omega of eq. 31 (r = 1): 1 / (k^2 - e^2) with k = kb for e > 0, ka for e <= 0; the hull of
/// both where the sign of e is not decided.
template <class T>
T omega(const T& e, const I& ka, const I& kb) {
  const T e2 = e * e;
  if (val(e).lower() > 0.0) return T(1.0) / (T(kb * kb) - e2);
  if (val(e).upper() <= 0.0) return T(1.0) / (T(ka * ka) - e2);
  if constexpr (std::is_same_v<T, I>) return ia::hull(I(1.0) / (kb * kb - e2), I(1.0) / (ka * ka - e2));
  throw std::logic_error("omega: undecided side for a derivative");
}
/// alpha_1 of eq. 32 (r = 1) at x1 with x_d, x_d' (T = Grad<1>: its derivative along the flow).
template <class T>
T alpha1(const Params& P, const T& x1, const T& xd, const T& xd_dot) {
  const T s = coef::sin(x1), c = coef::cos(x1);
  const T f1 = sim::formulas::f1_numerical<T>(s, c), g1 = sim::formulas::g1_numerical<T>(s, c);
  const T e1 = x1 - xd;
  const T Om = omega(e1, P.ka1, P.kb1);
  const I half = ia::enclose_ratio(1, 2);
  const T N = -(T(P.k11) * ppow(Om, (P.v - I(1.0)) * half) * sigpow(e1, P.v) +
                T(P.k12) * ppow(Om, (P.w - I(1.0)) * half) * sigpow(e1, P.w)) -
              T(half) * g1 * e1 - f1 + xd_dot;
  return N / g1;
}

/// The controller at a sample: everything the trigger needs, enclosed.
struct Decision {
  bool e1_zero = false;
  I e1{0.0}, e2{0.0}, ubar{0.0}, varpi{0.0}, cond{0.0};
};

Decision decide(const Params& P, const I& t, const IVec<3>& X, const I& dhat) {
  Decision D;
  const I xd = ia::sin(t), xdd = ia::cos(t), xddd = -ia::sin(t);
  D.e1 = X[0] - xd;
  if (ia::zero_in(D.e1)) {
    D.e1_zero = true;
    return D;
  }
  const I s1 = ia::sin(X[0]), c1 = ia::cos(X[0]), s2 = ia::sin(X[1]), c2 = ia::cos(X[1]);
  const I f1 = sim::formulas::f1_numerical<I>(s1, c1), g1 = sim::formulas::g1_numerical<I>(s1, c1);
  const I f2 = sim::formulas::fi_numerical<I>(s2, c2), g2 = sim::formulas::gi_numerical<I>(s2, c2);
  G1 x1(X[0]), xdg(xd), xddg(xdd);
  x1.d[0] = f1 + g1 * X[1];  // x1' along the model's flow
  xdg.d[0] = xdd;
  xddg.d[0] = xddd;
  const G1 a = alpha1(P, x1, xdg, xddg);
  D.e2 = X[1] - a.v;
  const I Om1 = omega(D.e1, P.ka1, P.kb1), Om2 = omega(D.e2, P.ka2, P.kb2);
  const I half = ia::enclose_ratio(1, 2);
  const I N = -(P.k21 * ia::pow(Om2, (P.v - I(1.0)) * half) * ia::sig_pow(D.e2, P.v) +
                P.k22 * ia::pow(Om2, (P.w - I(1.0)) * half) * ia::sig_pow(D.e2, P.w)) -
              f2 + a.d[0] - half * Om1 * g1 * D.e2 / Om2 - dhat;
  D.ubar = N / g2;
  const I u = X[2];
  I rho = P.rho, h = P.h;
  if (P.mode == sim::TriggerMode::aetm) {
    const I e2dot = f2 + g2 * u + dhat - a.d[0];
    I delta = e2dot;  // Delta = d|e2|/dt = sign(e2) e2' (0 at e2 = 0)
    if (D.e2.upper() < 0.0) delta = -e2dot;
    else if (!(D.e2.lower() > 0.0)) delta = ia::hull(ia::hull(e2dot, -e2dot), I(0.0));
    bool first = true;
    I scale(1.0);
    auto add = [&](const I& f) {
      scale = first ? f : ia::hull(scale, f);
      first = false;
    };
    if (delta.upper() > 0.0) add(P.eps);
    if (delta.lower() < 0.0) add(I(1.0) / P.eps);
    if (ia::zero_in(delta)) add(I(1.0));
    const I mag = ia::abs(D.e2);
    const bool far = mag.upper() > P.Phi.lower(), near = !(mag.lower() > P.Phi.upper());
    const I l_rho = far && near ? ia::hull(P.lambda1, P.lambda2) : (far ? P.lambda1 : P.lambda2);
    const I l_h = far && near ? ia::hull(P.lambda3, P.lambda4) : (far ? P.lambda3 : P.lambda4);
    rho = l_rho * scale;
    h = l_h * scale;
  }
  const I one_minus = I(1.0) - rho;
  D.varpi = -(I(1.0) + rho) * (D.ubar * ia::tanh(D.e2 * D.ubar / P.kappa) + D.e2 / (I(2.0) * one_minus * one_minus));
  D.cond = ia::abs(D.varpi - u) - (rho * ia::abs(u) + h);
  return D;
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
  double lo = y0 - 1.0, hi = y0 + 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m = lo + (hi - lo) / 2;
    if (m == lo || m == hi) break;
    (ia::median(q_at(P, m, y0, D, h)) < 0.0 ? lo : hi) = m;
  }
  double y = upper ? hi : lo, step = 1e-16 * (1.0 + std::abs(y));
  for (int i = 0; i < 100; ++i) {
    const I q = q_at(P, y, y0, D, h);
    if (upper ? q.lower() >= 0.0 : q.upper() <= 0.0) return y;
    y += upper ? step : -step;
    step *= 2;
  }
  return upper ? y0 + 1.0 : y0 - 1.0;  // unreachable in practice; still a bound by monotonicity
}
/// d~ at t + h from d~(t) in y. Comparison: d~' <= Dhi - kd phi(d~) =: G(d~) (G non-increasing),
/// so d~ stays below the solution of y' = G(y) from y_hi, which is <= y_hi + h max(0, G(y_hi)),
/// and, when G(y_hi) <= 0 (it decreases), <= the backward-Euler value (q(y(h)) <= 0 there since
/// G(y(s)) <= G(y(h)) on [0, h]). The lower bound is the mirror image with Dlo.
I observer_step(const Params& P, const I& y, const I& t, const I& h) {
  const I D = ddot(P, t + I(0.0, h.upper()));
  const I Gb = I(D.upper()) - P.kd * phi(P, I(y.upper()));
  double up = (I(y.upper()) + h * I(std::max(0.0, Gb.upper()))).upper();
  if (Gb.upper() <= 0.0) up = std::min(up, be_bound(P, y.upper(), D.upper(), h, true));
  const I Ga = I(D.lower()) - P.kd * phi(P, I(y.lower()));
  double lo = (I(y.lower()) + h * I(std::min(0.0, Ga.lower()))).lower();
  if (Ga.lower() >= 0.0) lo = std::max(lo, be_bound(P, y.lower(), D.lower(), h, false));
  return I(lo, up);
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
  auto set = LohnerSet<3>::box({enc(s.init.x1), enc(s.init.x2), I(0.0)});  // u = 0 before t = 0
  I dtilde = P.a2 * ia::cos(I(0.0)) + P.a1 * ia::sin(I(0.0)) - enc(s.init.dhat);  // d(0) - d_hat(0)
  const long K = static_cast<long>(std::ceil(o.t_end / s.sim.Ts - 1e-9));
  const I hs = P.Ts / I(static_cast<double>(o.substeps));
  const I ho = P.Ts / I(static_cast<double>(o.observer_substeps));
  CertifyResult R;
  R.min_margin_e1 = R.min_margin_e2 = INFINITY;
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
      stop(k, "width_blow_up", "state enclosure wider than max_width " + ia::to_string(X[0]) + ", " + ia::to_string(X[1]));
      break;
    }
    const I dhat = P.a1 * ia::sin(P.w1 * t) + P.a2 * ia::cos(P.w2 * t) - dtilde;
    const Decision D = decide(P, t, X, dhat);
    if (D.e1_zero) {
      stop(k, "e1_contains_zero", "e1 in " + ia::to_string(D.e1) + ": alpha_1' is unbounded at e1 = 0");
      break;
    }
    const bool fire = k == 0 || D.cond.lower() >= 0.0;
    if (!fire && !(D.cond.upper() < 0.0)) {
      R.stop_condition = D.cond;
      stop(k, "undecided_trigger", "trigger condition in " + ia::to_string(D.cond));
      break;
    }
    if (fire) {
      R.events.push_back({k, ia::median(t), D.varpi});
      set = LohnerSet<3>::box({X[0], X[1], D.varpi});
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
      const I e1 = st.whole[0] - ia::sin(T);
      const I m1 = ia::min(P.kb1 - e1, e1 + P.ka1);
      const I a = alpha1<I>(P, st.whole[0], ia::sin(T), ia::cos(T));
      const I e2 = st.whole[1] - a;
      const I m2 = ia::min(P.kb2 - e2, e2 + P.ka2);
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
    for (int j = 0; j < o.observer_substeps; ++j) dtilde = observer_step(P, dtilde, t + I(static_cast<double>(j)) * ho, ho);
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
