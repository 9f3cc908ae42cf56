#pragma once
// RapidCheck generators shared by the Lemma 2-5 properties (Zhang et
// al., Actuators 2025, 14, 231, Section 2, Lemmas 2-5).
//
// Mathematics. Every real-valued input is built from integers so that shrinking
// is meaningful and every generated value is an exact double:
//   decades(e_lo, e_hi) = m * 10^e,  m = k * 1e-6, k uniform in [10^6, 10^7),
//                         e uniform in [e_lo, e_hi]        (many decades),
//   offset(e_lo, e_hi)  = s * (k / 1000) * 10^-e, k uniform in [0, 9999],
//                         e uniform in [e_lo, e_hi], s = +-1 (a small step),
// and the value actually used is the double the expression evaluates to; the
// properties evaluate the lemma at that double exactly (point intervals), so
// the rounding of the generator never matters.
//
// Unlike rc::gen::inRange, these integers are uniform over the WHOLE range at
// every RapidCheck size (the hard regions must be reached from the first case),
// and each shrinks toward a chosen target: mantissas toward 1, exponents toward
// 0 (clamped into the range), offsets toward 0, signs toward +1, mode indices
// toward 0. A shrunk counterexample is therefore "small": mantissa 1, exponent
// near 0, the first mode.
#include <rapidcheck.h>

#include <initializer_list>
#include <vector>

namespace ftaudit::props::gen {

/// Integer uniform on [lo, hi] (both inclusive, lo <= target <= hi) whatever
/// RapidCheck's size; shrinks toward target.
rc::Gen<long> uniform_toward(long lo, long hi, long target);

/// +1.0 or -1.0 with equal probability; shrinks toward +1.
rc::Gen<double> sign();

/// true with probability 1/den; shrinks toward false.
rc::Gen<bool> one_in(long den);

/// m * 10^e as above; shrinks toward m = 1 and e = clamp(0, e_lo, e_hi).
rc::Gen<double> decades(int e_lo, int e_hi);

/// s * (k/1000) * 10^-e as above (0 <= |offset| < 10^(1-e_lo)); shrinks toward 0.
rc::Gen<double> offset(int e_lo, int e_hi);

/// Index i in [0, weights.size()) with probability weights[i] / sum; shrinks
/// toward mode 0.
rc::Gen<int> mode(std::initializer_list<int> weights);

}  // namespace ftaudit::props::gen
