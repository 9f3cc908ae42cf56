// The catalogue of lemma entries; see lemmas/proofs/catalogue.hpp.
#include "lemmas/proofs/catalogue.hpp"

#include "lemmas/proofs/lemma2.hpp"
#include "lemmas/proofs/lemma3.hpp"
#include "lemmas/proofs/lemma4.hpp"
#include "lemmas/proofs/lemma5.hpp"

namespace ftaudit::lemmas::proofs {

std::vector<EntrySpec> catalogue() {
  std::vector<EntrySpec> all;
  for (auto* f : {&lemma2_entries, &lemma3_entries, &lemma4_entries, &lemma5_entries}) {
    for (EntrySpec& e : f()) all.push_back(std::move(e));
  }
  return all;
}

std::string catalogue_ids() {
  std::string s;
  for (const EntrySpec& e : catalogue()) {
    if (!s.empty()) s += ", ";
    s += e.id;
  }
  return s;
}

}  // namespace ftaudit::lemmas::proofs
