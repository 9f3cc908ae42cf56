#pragma once
// One entry of `ftaudit lemmas`: a lemma of Zhang et al. (Actuators 2025, 14,
// 231, Section 2, Lemmas 2-5) as stated, or one of its mutated twins (a false
// variant that the same machinery must refute).
//
// Mathematics. Each entry is reduced (by the written argument in
// docs/lemmas.md, recorded in `reduction`) to one or more parts, each a claim
// "g >= 0 on a box" decided by the branch-and-bound prover
// (lemmas/prover/prover.hpp). The entry is
//   proved    iff every part is proved,
//   refuted   iff some part is refuted (its witness is a counterexample of the
//             entry's statement, mapped back to the statement's variables),
//   undecided otherwise.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lemmas/prover/prover.hpp"

namespace ftaudit::lemmas::proofs {

using ia::Interval;
using prover::Box;
using prover::Status;

struct Part {
  std::string name;  // e.g. "upper bound, x in [0, inf]"
  prover::Claim claim;
};

struct EntrySpec {
  std::string id;         // lemma2 ... lemma5, lemma5_twin_0.2784, ...
  std::string statement;  // the inequality as read (docs/lemmas.md)
  std::string domain;     // domain of the statement
  std::string reduction;  // one-line summary of the written reduction
  std::string twin_of;    // empty for a lemma as stated
  Status expected = Status::proved;
  std::vector<Part> parts;
  /// Optional: witness of a part (index, box) in the statement's variables.
  std::function<nlohmann::json(std::size_t, const Box&)> witness_in_statement;
  /// Optional: extra fields (Lemma 5: sharp constant).
  std::function<nlohmann::json()> extra;
};

struct EntryResult {
  std::string id;
  Status status = Status::undecided;
  std::size_t boxes = 0;
  double time_s = 0.0;
  std::vector<prover::Result> parts;
  nlohmann::json extra;
};

EntryResult run_entry(const EntrySpec& spec, const prover::Options& options);
nlohmann::json to_json(const EntrySpec& spec, const EntryResult& result);

/// Enclosure computed by f, or the whole line if f throws (a derivative that is
/// undefined somewhere in a box then gives no information, never a wrong one).
template <class F>
Interval or_whole(F&& f) {
  try {
    return ia::checked(f());
  } catch (const std::exception&) {
    return Interval::whole();
  }
}

}  // namespace ftaudit::lemmas::proofs
