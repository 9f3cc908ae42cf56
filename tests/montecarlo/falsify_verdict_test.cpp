// montecarlo/falsify_verdict.hpp: each verdict rule, its exact verdict line, and a mutated
// twin of each rule (a flipped comparison) that the same expectations must catch.
#include "montecarlo/falsify_verdict.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace mc = ftaudit::montecarlo;
using mc::FalsifyEvidence;
using mc::FalsifyVerdictKind;
using mc::Objective;

namespace {

const double kNoBound = std::nan("");

struct Case {
  FalsifyEvidence evidence;
  FalsifyVerdictKind expected;
};

// The expectations every correct rule table meets, boundaries included.
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {{Objective::margin, -0.25, 0, kNoBound}, FalsifyVerdictKind::barrier_reached},
      {{Objective::margin, 0.0, 0, kNoBound}, FalsifyVerdictKind::barrier_reached},  // on the barrier
      {{Objective::margin, 0.01, 0, kNoBound}, FalsifyVerdictKind::not_refuted},
      {{Objective::margin, 0.01, 5, kNoBound}, FalsifyVerdictKind::not_refuted},  // Zeno is not a margin rule
      {{Objective::inter_event, 0.0, 0, kNoBound}, FalsifyVerdictKind::zero_inter_event},
      {{Objective::inter_event, 0.0, 3, kNoBound}, FalsifyVerdictKind::zero_inter_event},  // first rule wins
      {{Objective::inter_event, 1e-3, 0, kNoBound}, FalsifyVerdictKind::not_refuted},
      {{Objective::inter_event, 1e-3, 1, kNoBound}, FalsifyVerdictKind::zeno_accumulation},
      {{Objective::settling, mc::kNeverSettledF, 0, 4.0}, FalsifyVerdictKind::never_settles},
      {{Objective::settling, mc::kNeverSettledF, 0, kNoBound}, FalsifyVerdictKind::never_settles},
      {{Objective::settling, -5.0, 0, 4.0}, FalsifyVerdictKind::settling_exceeds_bound},
      {{Objective::settling, -4.0, 0, 4.0}, FalsifyVerdictKind::not_refuted},  // T_s == T holds the bound
      {{Objective::settling, -3.0, 0, 4.0}, FalsifyVerdictKind::not_refuted},
      {{Objective::settling, -3.0, 0, kNoBound}, FalsifyVerdictKind::no_bound_given},
      {{Objective::settling, -3.0, 0, HUGE_VAL}, FalsifyVerdictKind::no_bound_given},
      {{Objective::settling, -3.0, 0, 0.0}, FalsifyVerdictKind::settling_exceeds_bound},
  };
  return c;
}

/// How many cases a rule table gets wrong.
int disagreements(std::span<const mc::FalsifyRule> rules) {
  int n = 0;
  for (const auto& c : cases())
    if (mc::falsify_verdict(c.evidence, rules).kind != c.expected) ++n;
  return n;
}

/// The production table with rule `k` replaced by `twin`.
std::vector<mc::FalsifyRule> with_rule(FalsifyVerdictKind k, bool (*twin)(const FalsifyEvidence&)) {
  const auto real = mc::falsify_rules();
  std::vector<mc::FalsifyRule> t(real.begin(), real.end());
  bool found = false;
  for (auto& r : t)
    if (r.kind == k) r.holds = twin, found = true;
  EXPECT_TRUE(found);
  return t;
}

}  // namespace

TEST(FalsifyVerdict, TheRulesGiveTheExpectedVerdictInEveryCase) {
  for (const auto& c : cases())
    EXPECT_EQ(mc::falsify_verdict(c.evidence).kind, c.expected)
        << "objective " << mc::to_string(c.evidence.objective) << ", f_worst " << c.evidence.worst_f << ", zeno "
        << c.evidence.zeno_runs << ", T " << c.evidence.t_bound_s;
  EXPECT_EQ(disagreements(mc::falsify_rules()), 0);
}

TEST(FalsifyVerdict, EveryVerdictLineIsTheOneFalsifyJsonCarries) {
  auto line = [](FalsifyEvidence e) { return mc::to_string(mc::falsify_verdict(e)); };
  EXPECT_EQ(line({Objective::margin, 0.5, 0, kNoBound}), "not_refuted");
  EXPECT_EQ(line({Objective::margin, -0.5, 0, kNoBound}), "refuted: a barrier is reached");
  EXPECT_EQ(line({Objective::inter_event, 0.0, 0, kNoBound}), "refuted: zero inter-event time");
  EXPECT_EQ(line({Objective::inter_event, 0.25, 2, kNoBound}),
            "refuted: Zeno-like accumulation in 2 run(s), worst inter-event time 0.25 s");
  EXPECT_EQ(line({Objective::settling, mc::kNeverSettledF, 0, kNoBound}),
            "refuted: a run never settles within the horizon");
  EXPECT_EQ(line({Objective::settling, -5.0, 0, 4.0}), "refuted: settling time exceeds --t-bound");
  EXPECT_EQ(line({Objective::settling, -3.0, 0, kNoBound}), "no bound given (--t-bound): worst settling time reported");
}

TEST(FalsifyVerdict, RefutedIsTrueExactlyForTheRefutingVerdicts) {
  EXPECT_FALSE(mc::falsify_verdict({Objective::margin, 1.0, 0, kNoBound}).refuted());
  EXPECT_FALSE(mc::falsify_verdict({Objective::settling, -1.0, 0, kNoBound}).refuted());
  EXPECT_TRUE(mc::falsify_verdict({Objective::margin, -1.0, 0, kNoBound}).refuted());
  EXPECT_TRUE(mc::falsify_verdict({Objective::inter_event, 1.0, 1, kNoBound}).refuted());
}

// Mutated twins: each rule with a flipped (or off-by-boundary) comparison.
TEST(FalsifyVerdict, MutatedTwinBarrierRuleWithAFlippedComparisonIsCaught) {
  EXPECT_GT(disagreements(
                with_rule(FalsifyVerdictKind::barrier_reached, [](const FalsifyEvidence& e) { return e.worst_f > 0; })),
            0);
  EXPECT_GT(disagreements(
                with_rule(FalsifyVerdictKind::barrier_reached, [](const FalsifyEvidence& e) { return e.worst_f < 0; })),
            0);
}

TEST(FalsifyVerdict, MutatedTwinZeroInterEventRuleWithAFlippedComparisonIsCaught) {
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::zero_inter_event,
                                    [](const FalsifyEvidence& e) { return e.worst_f >= 0; })),
            0);
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::zero_inter_event,
                                    [](const FalsifyEvidence& e) { return e.worst_f < 0; })),
            0);
}

TEST(FalsifyVerdict, MutatedTwinZenoRuleWithAFlippedComparisonIsCaught) {
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::zeno_accumulation,
                                    [](const FalsifyEvidence& e) { return e.zeno_runs == 0; })),
            0);
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::zeno_accumulation,
                                    [](const FalsifyEvidence& e) { return e.zeno_runs > 1; })),
            0);
}

TEST(FalsifyVerdict, MutatedTwinNeverSettlesRuleWithAFlippedComparisonIsCaught) {
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::never_settles,
                                    [](const FalsifyEvidence& e) { return e.worst_f > mc::kNeverSettledF; })),
            0);
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::never_settles,
                                    [](const FalsifyEvidence& e) { return e.worst_f < mc::kNeverSettledF; })),
            0);
}

TEST(FalsifyVerdict, MutatedTwinSettlingBoundRuleWithAFlippedComparisonIsCaught) {
  EXPECT_GT(disagreements(with_rule(
                FalsifyVerdictKind::settling_exceeds_bound,
                [](const FalsifyEvidence& e) { return std::isfinite(e.t_bound_s) && -e.worst_f < e.t_bound_s; })),
            0);
  EXPECT_GT(disagreements(with_rule(
                FalsifyVerdictKind::settling_exceeds_bound,
                [](const FalsifyEvidence& e) { return std::isfinite(e.t_bound_s) && -e.worst_f >= e.t_bound_s; })),
            0);
}

TEST(FalsifyVerdict, MutatedTwinNoBoundRuleWithAFlippedTestIsCaught) {
  EXPECT_GT(disagreements(with_rule(FalsifyVerdictKind::no_bound_given,
                                    [](const FalsifyEvidence& e) { return std::isfinite(e.t_bound_s); })),
            0);
}

TEST(FalsifyVerdict, ZenoFlaggedCountsTheGuardStatusAndTheDetector) {
  mc::SweepTable t;
  t.metric_names = {"zeno"};
  mc::SampleRecord guard{0, {}, {}, {0.0}, "zeno_guard"}, detected{1, {}, {}, {1.0}, "ok"},
      clean{2, {}, {}, {0.0}, "ok"};
  EXPECT_TRUE(mc::zeno_flagged(t, guard));
  EXPECT_TRUE(mc::zeno_flagged(t, detected));
  EXPECT_FALSE(mc::zeno_flagged(t, clean));
}
