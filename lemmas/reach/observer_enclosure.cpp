// The literal FTDO's error over one step, enclosed (lemmas/reach/observer_enclosure.hpp).
#include "lemmas/reach/observer_enclosure.hpp"

#include <algorithm>
#include <cmath>

namespace ftaudit::lemmas::reach::closed_loop {

I phi(const Params& P, const I& y) {
  return P.c1 * ia::sig_pow(y, P.iota) + P.c2 * ia::sig_pow(y, P.varsigma);
}

namespace {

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

}  // namespace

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

}  // namespace ftaudit::lemmas::reach::closed_loop
