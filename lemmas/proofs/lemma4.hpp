#pragma once
// Lemma 4 of Zhang et al. (Actuators 2025, 14, 231, Section 2, cited from
// [41]): for |eta| < 1 and every positive integer m,
//
//   log(1 / (1 - eta^(2m))) <= eta^(2m) / (1 - eta^(2m)).
//
// Reduction (docs/lemmas.md, written): s = eta^(2m) = (eta^2)^m ranges over
// exactly [0, 1) (m = 1, eta = sqrt(s) attains every s), and
// log(1/(1-s)) = -log(1-s). So the lemma is F(s) = s/(1-s) + log(1-s) >= 0 on
// [0, 1). Machine-checked in two parts:
//   * s in [0, 1 - 2^-20]: F' = s/(1-s)^2 >= 0, so F >= F(0) = 0 (the
//     equality at s = 0 is closed by monotonicity, not bisection);
//   * s in [1 - 2^-20, 1) via w = s/(1-s) in [2^20 - 1, inf): F = w - log(1+w),
//     increasing (derivative w/(1+w) >= 0), so F >= F(2^20 - 1) > 0; this is
//     the s -> 1 end, where both sides tend to infinity.
// Twins (false, refuted in the statement's variables eta, fixed m):
//   lemma4_twin_reversed:       >= instead of <=, m = 2;
//   lemma4_twin_no_denominator: eta^(2m) instead of eta^(2m)/(1 - eta^(2m)), m = 1.
#include <vector>

#include "lemmas/proofs/entry.hpp"

namespace ftaudit::lemmas::proofs {

std::vector<EntrySpec> lemma4_entries();

}  // namespace ftaudit::lemmas::proofs
