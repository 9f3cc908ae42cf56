#pragma once
// Branch-and-bound prover over boxes, on the rigorous interval core
// (lemmas/interval/interval.hpp). It decides claims of the form
//
//     for all x in D:  g(x) >= 0,       D = [l_1, u_1] x ... x [l_k, u_k]
//
// (bounds may be infinite), the shape to which Lemmas 2-5 of Zhang et al.
// (Actuators 2025, 14, 231, Section 2) are reduced in lemmas/proofs/.
//
// Mathematics. The claim supplies an inclusion function G (G(B) contains
// g(B) for every box B) and optionally an enclosure dG(B) of the gradient of g
// over B (g continuous on B, differentiable in its interior). Each box B of a
// depth-first work list is decided by the first rule that applies:
//   1. enclosure:  inf G(B) >= 0                      -> g >= 0 on B.
//                  sup G(B) <  0                      -> refuted, witness B.
//   2. probe:      sup G({c}) < 0 at the centre c     -> refuted, witness {c}.
//   3. monotone face: if dG_i(B) >= 0 (<= 0) for a coordinate i, then by the
//      mean value theorem min_B g is attained on the face x_i = l_i (x_i = u_i);
//      B is replaced by that face (all such coordinates at once). This closes
//      tight points where g = 0 on a face (Lemma 2 at r = 1, Lemma 3 at t = 1,
//      Lemma 4 at s = 0) and unbounded tails (Lemma 5 as x -> inf).
//   4. mean value: g(B) subset G({c}) + sum_i dG_i(B) (B_i - c_i); inf >= 0
//      -> g >= 0 on B (second-order accurate near smooth extrema).
//   5. otherwise B is bisected along its widest coordinate (an infinite
//      coordinate [l, inf] is split at max(1, 4 l), so tails are reached).
// The outcome is a value: proved (every box closed), refuted (a witness box on
// which g < 0 is certain), or undecided (box budget or depth exhausted, or a
// box that cannot be split; the unresolved boxes and the reason are returned).
// A domain error inside G or dG (e.g. log of a box reaching 0, a NaN bound) on
// some box only makes that box unknown; it is recorded, never ignored.
#include <cstddef>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lemmas/interval/interval.hpp"

namespace ftaudit::lemmas::prover {

using ia::Interval;
using Box = std::vector<Interval>;

enum class Status { proved, refuted, undecided };
std::string to_string(Status s);

/// for all x in domain: value(x) >= 0.
struct Claim {
  std::string name;                    // e.g. "H(r, theta) >= 0"
  std::vector<std::string> variables;  // names, one per coordinate
  Box domain;
  std::function<Interval(const Box&)> value;                  // inclusion function G
  std::function<std::vector<Interval>(const Box&)> gradient;  // optional dG
};

struct Options {
  std::size_t max_boxes = 2'000'000;  // boxes examined before giving up
  int max_depth = 200;                // bisections along one branch
  bool probe_centres = true;          // rule 2
};

/// How many boxes each rule closed or reduced.
struct RuleCounts {
  std::size_t enclosure = 0, monotone_face = 0, mean_value = 0, bisected = 0, errors = 0;
};

struct Result {
  Status status = Status::undecided;
  std::size_t boxes = 0;                  // boxes examined
  std::optional<Box> witness;             // refuted: g < 0 certainly on this box
  std::optional<Interval> witness_value;  // enclosure of g on the witness
  std::vector<Box> remaining;             // undecided: unresolved boxes (at most 64 kept)
  std::size_t remaining_count = 0;        // undecided: their total number
  std::string why;                        // undecided: reason; proved/refuted: rule summary
  RuleCounts rules;
  double time_s = 0.0;
};

Result prove(const Claim& claim, const Options& options = {});

/// [lo, hi] with infinite bounds written as the strings "inf" / "-inf" (JSON
/// has no infinities).
nlohmann::json interval_json(const Interval& x);
nlohmann::json box_json(const Box& box, const std::vector<std::string>& variables);
nlohmann::json to_json(const Result& result, const std::vector<std::string>& variables);

}  // namespace ftaudit::lemmas::prover
