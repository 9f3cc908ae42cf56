#include "montecarlo/falsify_verdict.hpp"

#include "src/core/enum_names.hpp"

namespace ftaudit::montecarlo {

namespace {
constexpr FalsifyRule kRules[] = {
    {Objective::margin, FalsifyVerdictKind::barrier_reached, [](const FalsifyEvidence& e) { return e.worst_f <= 0; }},
    {Objective::inter_event, FalsifyVerdictKind::zero_inter_event,
     [](const FalsifyEvidence& e) { return e.worst_f <= 0; }},
    {Objective::inter_event, FalsifyVerdictKind::zeno_accumulation,
     [](const FalsifyEvidence& e) { return e.zeno_runs > 0; }},
    {Objective::settling, FalsifyVerdictKind::never_settles,
     [](const FalsifyEvidence& e) { return e.worst_f <= kNeverSettledF; }},
    {Objective::settling, FalsifyVerdictKind::settling_exceeds_bound,
     [](const FalsifyEvidence& e) { return std::isfinite(e.t_bound_s) && -e.worst_f > e.t_bound_s; }},
    {Objective::settling, FalsifyVerdictKind::no_bound_given,
     [](const FalsifyEvidence& e) { return !std::isfinite(e.t_bound_s); }},
};

// The verdict lines (zeno_accumulation adds its count and worst time, see to_string).
constexpr EnumName<FalsifyVerdictKind> kVerdictTexts[] = {
    {"not_refuted", FalsifyVerdictKind::not_refuted},
    {"refuted: a barrier is reached", FalsifyVerdictKind::barrier_reached},
    {"refuted: zero inter-event time", FalsifyVerdictKind::zero_inter_event},
    {"refuted: Zeno-like accumulation", FalsifyVerdictKind::zeno_accumulation},
    {"refuted: a run never settles within the horizon", FalsifyVerdictKind::never_settles},
    {"refuted: settling time exceeds --t-bound", FalsifyVerdictKind::settling_exceeds_bound},
    {"no bound given (--t-bound): worst settling time reported", FalsifyVerdictKind::no_bound_given},
};
}  // namespace

std::span<const FalsifyRule> falsify_rules() {
  return kRules;
}

bool FalsifyVerdict::refuted() const {
  return kind != FalsifyVerdictKind::not_refuted && kind != FalsifyVerdictKind::no_bound_given;
}

FalsifyVerdict falsify_verdict(const FalsifyEvidence& e, std::span<const FalsifyRule> rules) {
  FalsifyVerdict v;
  v.zeno_runs = e.zeno_runs;
  v.worst_f = e.worst_f;
  for (const auto& r : rules)
    if (r.objective == e.objective && r.holds(e)) {
      v.kind = r.kind;
      break;
    }
  return v;
}

std::string to_string(const FalsifyVerdict& v) {
  if (v.kind == FalsifyVerdictKind::zeno_accumulation)
    return "refuted: Zeno-like accumulation in " + std::to_string(v.zeno_runs) + " run(s), worst inter-event time " +
           format_number(v.worst_f) + " s";
  return name_of(kVerdictTexts, v.kind);
}

bool zeno_flagged(const SweepTable& t, const SampleRecord& r) {
  return r.status == "zeno_guard" || t.metric(r, "zeno") > 0;
}

}  // namespace ftaudit::montecarlo
