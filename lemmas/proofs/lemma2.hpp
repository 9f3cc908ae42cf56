#pragma once
// Lemma 2 of Zhang et al. (Actuators 2025, 14, 231, Section 2; Young's
// inequality with a weight, cited from [39]):
//
//   x y <= (q^a / a) |x|^a + |y|^b / (b q^b),
//   x, y in R, q > 0, a > 1, b > 1, 1/a + 1/b = 1.
//
// Reduction (docs/lemmas.md, written, not machine-checked): x y <= |x||y|;
// X = q|x|, Y = |y|/q; u = X^a, v = Y^b, theta = 1/a in (0, 1): the claim is
// u^theta v^(1-theta) <= theta u + (1-theta) v. v = 0 is trivial; otherwise
// divide by v (homogeneity of degree 1), r = u/v, and for r > 1 swap the roles
// (r -> 1/r, theta -> 1 - theta). Machine-checked part:
//   H(r, theta) = theta (r - 1) + (1 - r^theta) >= 0  on [0, 1] x [0, 1]
// (equality on r = 1, closed by monotonicity: dH/dr = theta (1 - r^(theta-1)) <= 0).
// Twins (false, must be refuted, checked in the statement's variables):
//   lemma2_twin_half_weight: q^a/(2a) instead of q^a/a;
//   lemma2_twin_exponent_a:  |y|^a/(a q^a) instead of |y|^b/(b q^b).
#include <vector>

#include "lemmas/proofs/entry.hpp"

namespace ftaudit::lemmas::proofs {

std::vector<EntrySpec> lemma2_entries();

}  // namespace ftaudit::lemmas::proofs
