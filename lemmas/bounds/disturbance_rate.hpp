#pragma once
// D1 = sup_{0 <= t <= H} |d'(t)| for the paper's disturbance (Sec. 4.1, Assumption 2,
// eq. 15): d(t) = a1 sin(w1 t) + a2 cos(w2 t), so
//   f(t) := d'(t) = a1 w1 cos(w1 t) - a2 w2 sin(w2 t),
//   |f''(t)| <= M := |a1| w1^3 + |a2| w2^3.
// Rigorous enclosure [D1_lo, D1_hi]: |f(t)| is enclosed at dyadic nodes t in
// 128-bit MPFR interval arithmetic (directed rounding; the frequencies' enclosures,
// e.g. of 0.4 pi, come from ia::pi() upstream; sin/cos of a narrow argument [a, b]
// enclosed by [sin_RNDD(a) - (b-a), sin_RNDU(a) + (b-a)], since |sin'| <= 1). On a
// cell [a, b] of width w, f lies within M w^2/8 of its chord, so
//   sup_cell |f| <= max(upper|f(a)|, upper|f(b)|) + M w^2 / 8.
// Branch and bound: a coarse dyadic grid (<= 1024 cells) whose cells are bisected
// while their bound exceeds the best attained value by more than 1e-13; then
//   D1_lo = max over nodes of lower|f(t)|   (an attained value),
//   D1_hi = max over final cells of their bound.
// For w1 = 0.4 pi, w2 = 0.7 pi the period is 20 s, so H >= 20 gives sup over all t.
// Every coefficient is an interval of doubles (e.g. the enclosure of 0.4 pi, hulled
// with the double the closed loop uses); the enclosure then holds for every
// coefficient in the box (lower bound: attained for each of them; upper bound:
// valid for all of them).
#include <array>

namespace ftaudit::lemmas::bounds {

/// Coefficient box of d(t) (each [lo, hi]); bound_inputs.hpp fills it from a scenario.
struct DisturbanceSpec {
  std::array<double, 2> a1{0.0, 0.0}, a2{0.0, 0.0};  // amplitudes
  std::array<double, 2> w1{0.0, 0.0}, w2{0.0, 0.0};  // angular frequencies, rad/s
  double horizon = 20.0;                             // s
};

struct RateEnclosure {
  double lo = 0.0, hi = 0.0;     // D1 in [lo, hi], outward rounded to double
  double t_argmax = 0.0;         // node where the lower bound is attained
  double step = 0.0;             // smallest final cell width
  long nodes = 0;                // evaluations of f
  double curvature_bound = 0.0;  // M (rounded up)
};

/// Encloses sup_{0<=t<=H} |d'(t)|. max_evaluations caps the bisection (the
/// enclosure stays rigorous, only wider). Throws InvalidParameter for a bad spec.
RateEnclosure enclose_disturbance_rate(const DisturbanceSpec& spec, long max_evaluations = 1L << 17);

}  // namespace ftaudit::lemmas::bounds
