#pragma once
// Lemma 3 of Zhang et al. (Actuators 2025, 14, 231, Section 2, cited from
// [40]): for xi_1..xi_n >= 0,
//   (i)  sum xi_i^s1 >= (sum xi_i)^s1                     for 0 < s1 < 1,
//   (ii) sum xi_i^s2 >= n^(1 - s2) (sum xi_i)^s2          for s2 > 1.
//
// Reduction (docs/lemmas.md, written): both sides are homogeneous of degree s
// in xi; if sum xi = 0 every xi is 0; otherwise normalise.
//   (i)  sum xi = 1, so xi_i in [0, 1] and xi_i^s1 >= xi_i; summing gives (i).
//        Machine-checked: P(xi, s) = xi^s (1 - xi^(1-s)) >= 0 on [0,1] x [0,1].
//   (ii) tangent line of the convex t -> t^s2 at the mean m = (sum xi)/n:
//        xi^s2 >= m^s2 + s2 m^(s2-1)(xi - m); summing, sum xi^s2 >= n m^s2
//        = n^(1-s2)(sum xi)^s2. By homogeneity m = 1. Machine-checked:
//        T(t, s) = t^s - 1 - s (t - 1) >= 0 on [0, 1] x [1, 1e6] and
//        [1, inf] x [1, 1e6] (equality at t = 1, closed by monotonicity:
//        dT/dt = s (t^(s-1) - 1) has the sign of t - 1).
// Both reductions hold for every n >= 1 (no bound N is needed).
// Twins (false, refuted in the statement's variables):
//   lemma3_twin_n_pow_sigma_minus_1: n^(s2 - 1) instead of n^(1 - s2), n = 3;
//   lemma3_twin_concave_reversed:    (i) with <= instead of >=, n = 2.
#include <vector>

#include "lemmas/proofs/entry.hpp"

namespace ftaudit::lemmas::proofs {

/// Upper end of the s2 range of the machine-checked part of (ii).
inline constexpr double kLemma3SigmaMax = 1e6;

std::vector<EntrySpec> lemma3_entries();

}  // namespace ftaudit::lemmas::proofs
