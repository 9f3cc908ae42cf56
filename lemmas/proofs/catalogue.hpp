#pragma once
// The list of entries of `ftaudit lemmas`: Lemmas 2-5 of Zhang et al.
// (Actuators 2025, 14, 231, Section 2) as stated, each followed by its mutated
// twins, in a fixed order (ids lemma2, lemma2_twin_..., ..., lemma5_twin_...).
#include <string>
#include <vector>

#include "lemmas/proofs/entry.hpp"

namespace ftaudit::lemmas::proofs {

std::vector<EntrySpec> catalogue();

/// Comma-separated ids of catalogue(), for error messages.
std::string catalogue_ids();

}  // namespace ftaudit::lemmas::proofs
