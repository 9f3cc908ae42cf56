#pragma once
// Lemma 5 of Zhang et al. (Actuators 2025, 14, 231, Section 2, cited from
// [42]): for every upsilon in R and tau > 0,
//
//   upsilon tanh(upsilon / tau) >= 0,
//   0 <= |upsilon| - upsilon tanh(upsilon / tau) <= 0.2785 tau.
//
// Reduction (docs/lemmas.md, written): with x = upsilon/tau the middle term is
// tau g(x), g(x) = |x| - x tanh x (homogeneity), and g is even (symmetry), so
// the lemma is 0 <= h(x) <= 0.2785 for x >= 0, h(x) = x (1 - tanh x).
// Machine-checked on the closed half-line [0, inf]:
//   * x tanh x >= 0 (the first inequality, tau x tanh x);
//   * lower: h(x) = x (1 - tanh x) >= 0 (factored form; equality at x = 0);
//   * upper: 0.2785 - h(x) >= 0, with h'(x) = (1 - tanh x)(1 - x(1 + tanh x))
//     closing the unbounded tail by monotonicity (h' <= 0 for x >= 1).
// Sharp constant: c* = max_{x >= 0} h(x). With u = 2x, h = u/(e^u + 1) and
// sign h'(x) = -sign phi(u), phi(u) = u - 1 - e^(-u), strictly increasing; so
// h has one maximum, at u* = the root of phi, and c* = h(u*/2) = u* - 1
// (= W(1/e), Lambert W). u* is enclosed by certified sign changes of phi
// (bisection with interval signs), c* by [u* - 1] intersected with h([u*]/2).
// Twins (false, must be refuted):
//   lemma5_twin_0.2784:           0.2784 instead of 0.2785;
//   lemma5_twin_sharp_minus_1e-10: the constant c*_lo - 1e-10, just below c*;
//   lemma5_twin_lower_0.001:      0.001 tau <= |upsilon| - upsilon tanh(upsilon/tau).
#include <vector>

#include "lemmas/proofs/entry.hpp"

namespace ftaudit::lemmas::proofs {

struct SharpConstant {
  Interval u;          // root of u - 1 - e^(-u)
  Interval maximiser;  // x* = u*/2
  Interval value;      // c* = max_{x>=0} x (1 - tanh x)
  int bisections = 0;
  bool certified = false;  // sign change of phi verified at both ends
};

/// The enclosure of c*, computed (never hard-coded) on every call.
SharpConstant lemma5_sharp_constant();

/// h(X) = X (1 - tanh X), an enclosure of x (1 - tanh x) over X subset [0, inf].
Interval lemma5_h(const Interval& x);
/// Enclosure of h'(x) = (1 - tanh x)(1 - x (1 + tanh x)) over X.
Interval lemma5_dh(const Interval& x);

std::vector<EntrySpec> lemma5_entries();

}  // namespace ftaudit::lemmas::proofs
