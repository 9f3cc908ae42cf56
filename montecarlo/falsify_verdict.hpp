#pragma once
// The verdict of a falsification run (`ftaudit falsify`): which claim of the paper the
// worst case found refutes, from f_worst = min(optimiser best f, Monte Carlo best f)
// (f as in falsify.hpp) and the number of Zeno-flagged runs.
//
// Rules, per objective, the first that holds wins; none -> not_refuted:
//   margin       f_worst <= 0                      a barrier is reached (Theorem 2, constraints)
//   inter_event  f_worst <= 0                      zero inter-event time (eq. 70)
//                zeno_runs > 0                     Zeno-like accumulation (zeno.hpp)
//   settling     f_worst <= kNeverSettledF         a run never settles within the horizon
//                T given and -f_worst > T          settling time exceeds --t-bound (eq. 68)
//                T not given                       no bound: the worst settling time is reported
// The rules are data (FalsifyRule); falsify_verdict() reads a rule table, so a test can
// run a mutated twin of the table through the same evaluation.
#include <cmath>
#include <cstddef>
#include <span>
#include <string>

#include "montecarlo/falsify.hpp"
#include "montecarlo/table.hpp"

namespace ftaudit::montecarlo {

enum class FalsifyVerdictKind {
  not_refuted,
  barrier_reached,
  zero_inter_event,
  zeno_accumulation,
  never_settles,
  settling_exceeds_bound,
  no_bound_given,
};

struct FalsifyEvidence {
  Objective objective = Objective::margin;
  double worst_f = std::nan("");    ///< min(optimiser best f, Monte Carlo best f)
  std::size_t zeno_runs = 0;        ///< runs flagged Zeno-like or stopped by the Zeno guard
  double t_bound_s = std::nan("");  ///< --t-bound T; NaN (or any non-finite) when not given
};

struct FalsifyVerdict {
  FalsifyVerdictKind kind = FalsifyVerdictKind::not_refuted;
  std::size_t zeno_runs = 0;
  double worst_f = std::nan("");
  bool refuted() const;
};

struct FalsifyRule {
  Objective objective;
  FalsifyVerdictKind kind;
  bool (*holds)(const FalsifyEvidence&);
};

/// The rules of the header comment, in order.
std::span<const FalsifyRule> falsify_rules();

/// The first rule of `rules` for e.objective that holds, else not_refuted.
FalsifyVerdict falsify_verdict(const FalsifyEvidence& e, std::span<const FalsifyRule> rules = falsify_rules());

/// The verdict line of falsify.json, e.g. "refuted: a barrier is reached", "not_refuted".
std::string to_string(const FalsifyVerdict& v);

/// A row counts as Zeno-flagged when the Zeno guard stopped it or the detector flagged it.
bool zeno_flagged(const SweepTable& t, const SampleRecord& r);

}  // namespace ftaudit::montecarlo
