#pragma once
// Rigorous interval arithmetic: the foundation of every claim ftaudit calls
// *proved* (Lemmas 2-5 of Zhang et al., Actuators 2025, 14, 231, Section 2, and
// the settling-time bounds of Lemma 1 / Theorems 1-2).
//
// Mathematics. An Interval X = [x_lo, x_hi] (doubles, possibly infinite bounds)
// stands for the set {x in R : x_lo <= x <= x_hi}. Every operation f returns an
// interval F with f(X) subset F (the *inclusion property*):
//   * + - * / sqrt, powi: Boost.Numeric.Interval with outward (directed)
//     hardware rounding, policy save_state<rounded_arith_opp<double>> (round
//     upward, lower bounds by negation; the caller's rounding mode is restored
//     after each operation). The library is compiled with -frounding-math so
//     that the compiler neither constant-folds nor reorders across mode changes;
//     outward_rounding_self_test() checks at run time that rounding really is
//     directed on this platform.
//   * exp, log, tanh, sin, cos, pow, sig_pow, pi and decimal/ratio constants: MPFR 4 with
//     directed rounding (MPFR_RNDD for lower, MPFR_RNDU for upper bounds) at 53
//     bits, followed by mpfr_get_d in the same direction. MPFR's functions are
//     correctly rounded, so each bound is the nearest double on the safe side
//     (at most 1 ulp from the exact value, 0 ulp if it is a double). exp, log,
//     tanh are increasing, so an interval costs two MPFR calls (one for a point).
//     sin, cos: the hull of the directed-rounded values at the two end points,
//     widened to +1 / -1 where X may contain a maximiser / minimiser (decided
//     with an outward enclosure of X / (2 pi): a possible critical point is
//     always counted, so the test errs only towards a wider result); X of width
//     >= 2 pi or with an infinite bound gives [-1, 1].
//     Boost's transc.hpp / rounded_transc_std is NOT used: it trusts libm.
//   * Checking: checking_catch_nan<checking_no_empty>: creating an interval from
//     a NaN bound throws std::invalid_argument, creating an empty interval
//     throws std::runtime_error. Boost's arithmetic operators do not re-check
//     their results, so inf - inf inside an operator can still produce a NaN
//     bound; ia::checked(X) throws std::domain_error for such a result (the
//     prover applies it to every enclosure it decides with).
//
// Domain policies (documented contract, tested in tests/lemmas/interval):
//   * log(X): domain x > 0. If x_hi <= 0 (no point of X in the domain) it throws
//     std::domain_error; if x_lo <= 0 < x_hi it returns [-inf, log(x_hi)], the
//     enclosure of log over X ∩ (0, inf).
//   * pow(X, Y) = x^y: requires x_lo >= 0 (else std::domain_error), with the
//     conventions 0^0 = 1, 0^y = +inf for y < 0 (those of C99/MPFR). x^y is
//     monotone in each variable on [0, inf]^2 x R with these conventions, so the
//     range over a box is the hull of the four corner values.
//   * sig_pow(X, P) = sign(x)|x|^p with sign(0) = 0: odd in x; requires p_lo >= 0
//     when 0 is in X (else std::domain_error).
//   * sqrt(X): Boost semantics (hardware sqrt is correctly rounded in each
//     direction): the part of X below 0 is ignored; x_hi < 0 throws.
//   * Comparisons: use the explicit certain/possible functions
//     (boost::numeric::interval_lib::cerlt, poslt, ...). The plain operators < >
//     throw on overlap (Boost's default), never guess.
#include <boost/numeric/interval/arith.hpp>
#include <boost/numeric/interval/arith2.hpp>
#include <boost/numeric/interval/arith3.hpp>
#include <boost/numeric/interval/checking.hpp>
#include <boost/numeric/interval/compare.hpp>
#include <boost/numeric/interval/hw_rounding.hpp>
#include <boost/numeric/interval/interval.hpp>
#include <boost/numeric/interval/policies.hpp>
#include <boost/numeric/interval/rounded_arith.hpp>
#include <boost/numeric/interval/utility.hpp>
#include <string>
#include <string_view>

namespace ftaudit::lemmas::ia {

namespace bil = boost::numeric::interval_lib;

using Rounding = bil::save_state<bil::rounded_arith_opp<double>>;
using Checking = bil::checking_catch_nan<double, bil::checking_no_empty<double>>;
using Interval = boost::numeric::interval<double, bil::policies<Rounding, Checking>>;

// ---- Boost's rounding-exact utilities, re-exported (no libm involved) ----
using boost::numeric::abs;
using boost::numeric::hull;
using boost::numeric::in;
using boost::numeric::intersect;
using boost::numeric::max;
using boost::numeric::median;
using boost::numeric::min;
using boost::numeric::square;
using boost::numeric::subset;
using boost::numeric::width;
using boost::numeric::zero_in;

// ---- MPFR-backed transcendental functions (inclusion property, see above) ----
Interval exp(const Interval& x);
Interval log(const Interval& x);  // domain x > 0; see policy above
Interval tanh(const Interval& x);
Interval sin(const Interval& x);
Interval cos(const Interval& x);
Interval pow(const Interval& x, const Interval& y);      // x >= 0
Interval sig_pow(const Interval& x, const Interval& p);  // sign(x)|x|^p

// ---- exact-rounding algebraic operations (Boost, hardware directed rounding) ----
Interval powi(const Interval& x, int n);  // x^n, any sign of x, n may be negative
Interval sqrt(const Interval& x);

// ---- constants, enclosed, never rounded to nearest ----
/// Tightest double enclosure of a decimal literal ("0.2785", "-1e-3", "7"):
/// [RNDD(v), RNDU(v)], a point iff v is a double. Throws InvalidParameter
/// (field "decimal") for anything that is not a finite decimal number.
Interval enclose_decimal(std::string_view decimal);
/// Tightest enclosure of p/q. Throws InvalidParameter (field "q") for q = 0.
Interval enclose_ratio(long p, long q);
/// Tightest enclosure of pi.
Interval pi();

// ---- helpers ----
/// X itself, or std::domain_error if a bound is NaN (see Checking above).
const Interval& checked(const Interval& x);
/// Number of doubles strictly between lower and upper, plus one (0 for a point):
/// the width of X in ulps. Infinite bounds give UINT64_MAX.
unsigned long long width_ulps(const Interval& x);
/// "[lo, hi]" with 17 significant digits (round-trip exact).
std::string to_string(const Interval& x);

/// Proves on this platform, at run time, that interval arithmetic is outward
/// rounded: 1/3, 0.1+0.2, sqrt(2), exp(1), log(2), tanh(1) and 2/3 are strictly
/// enclosed (lower < exact < upper, checked against MPFR), results do not
/// collapse under constant folding, and the caller's rounding mode
/// (FE_TONEAREST) is restored afterwards. Returns false on any failure.
bool outward_rounding_self_test();

}  // namespace ftaudit::lemmas::ia
