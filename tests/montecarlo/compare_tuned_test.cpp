// The tuned-at-equal-effort protocol (montecarlo/compare_tuned.hpp).
#include "montecarlo/compare_tuned.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "src/core/error.hpp"
#include "src/sim/simulate_baseline.hpp"

using namespace ftaudit::montecarlo;
namespace sim = ftaudit::sim;

namespace {
std::string refused(const TuneConfig& c) {
  try {
    check_tune_config(c);
  } catch (const ftaudit::InvalidParameter& e) {
    return e.field();
  }
  return "";
}
}  // namespace

TEST(CompareTuned, SpacesNameScenarioKeysAndHoldTheDefaults) {
  for (const char* m : {"rbfnn", "fts", "fteso"}) {
    const sim::Scenario s = sim::documented_scenario(m, sim::Example::numerical, sim::Monitor::sampled);
    for (const auto& p : tune_space(m)) {
      sim::Scenario t = s;
      EXPECT_NO_THROW(sim::set_value(t, p.key, "1")) << p.key;
      EXPECT_LT(p.lo, p.hi);
    }
    // The low corner of the box is a valid scenario (at the high one fts's alpha_1(0) can put
    // e2(0) outside its barrier: the search counts such gains as failed runs).
    std::vector<std::pair<std::string, double>> lo;
    for (const auto& p : tune_space(m)) lo.emplace_back(p.key, p.lo);
    EXPECT_NO_THROW(tuned_scenario(m, sim::Example::numerical, sim::Monitor::sampled, lo)) << m;
  }
  EXPECT_THROW(tune_space("proposed"), ftaudit::InvalidParameter);
}

TEST(CompareTuned, RefusesBadSettingsNamingTheField) {
  TuneConfig c;
  c.budget = 1;
  EXPECT_EQ(refused(c), "--budget");
  c = {};
  c.objective = "rms_e1_5_20s";
  EXPECT_EQ(refused(c), "objective");
  c = {};
  c.algorithm = "GN_DIRECT";
  EXPECT_EQ(refused(c), "algorithm");
}

TEST(CompareTuned, TuningNeverReturnsWorseThanTheDocumentedGainsWhenTheyAreFeasible) {
  // fts at its documented gains has less effort than the proposed method on the numerical
  // example (docs/baselines.md), so the search starts feasible and keeps the best it saw.
  const auto ex = sim::Example::numerical;
  const auto m = sim::Monitor::fixed_step;
  const sim::CompareRun prop = sim::run_documented("proposed", ex, m);
  const sim::CompareRun fts = sim::run_documented("fts", ex, m);
  ASSERT_LE(fts.record.max_abs_u, prop.record.max_abs_u);
  ASSERT_LE(fts.record.int_u2, prop.record.int_u2);
  TuneConfig c;
  c.budget = 15;
  const TuneResult r = tune_baseline("fts", ex, m, prop.record, c);
  EXPECT_TRUE(r.feasible);
  EXPECT_LE(r.best.iae_e1, fts.record.iae_e1);
  EXPECT_LE(r.best.max_abs_u, prop.record.max_abs_u);
  EXPECT_LE(r.best.int_u2, prop.record.int_u2);
  EXPECT_LE(r.evaluations, 15);
  // The reported gains reproduce the reported record.
  const sim::Scenario s = tuned_scenario("fts", ex, m, r.gains);
  const sim::BaselineResult again = sim::simulate_baseline(s, true);
  EXPECT_EQ(sim::to_json(sim::compare_record("fts", s, again.run)), sim::to_json(r.best));
}

TEST(CompareTuned, KeepsEveryEvaluationAndSummarisesTheRatioOverTheFeasibleOnes) {
  const auto ex = sim::Example::numerical;
  const auto m = sim::Monitor::fixed_step;
  const sim::CompareRun prop = sim::run_documented("proposed", ex, m);
  TuneConfig c;
  c.budget = 6;
  const TuneResult r = tune_baseline("fts", ex, m, prop.record, c);
  ASSERT_EQ(static_cast<long>(r.evaluated.size()), r.evaluations);
  // The first evaluation is the documented default (the search starts there; the gains' round
  // trip through the unit cube moves them by rounding, which the finite-time law amplifies).
  const sim::CompareRun fts = sim::run_documented("fts", ex, m);
  ASSERT_TRUE(r.evaluated.front().ok);
  EXPECT_NEAR(r.evaluated.front().iae_e1, fts.record.iae_e1, 1e-4 * fts.record.iae_e1);
  const nlohmann::json j = to_json(r, prop.record, ex, m);
  ASSERT_EQ(j["evaluated"].size(), r.evaluated.size());
  long feasible = 0, wins = 0;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& e : j["evaluated"]) {
    if (!e["feasible"].get<bool>()) continue;
    ++feasible;
    wins += e["proposed_wins"].get<bool>();
    const double q = e["iae_e1"].get<double>() / prop.record.iae_e1;
    EXPECT_DOUBLE_EQ(e["ratio"].get<double>(), q);
    EXPECT_EQ(e["proposed_wins"].get<bool>(), q > 1.0);
    lo = std::min(lo, q);
    hi = std::max(hi, q);
  }
  const nlohmann::json s = j["evaluated_summary"];
  EXPECT_EQ(s["feasible"].get<long>(), feasible);
  EXPECT_EQ(s["proposed_wins"].get<long>(), wins);
  ASSERT_GT(feasible, 0);
  EXPECT_DOUBLE_EQ(s["ratio_min"].get<double>(), lo);
  EXPECT_DOUBLE_EQ(s["ratio_max"].get<double>(), hi);
  // The best feasible evaluation is the reported result, and its ratio the lowest.
  EXPECT_DOUBLE_EQ(j["ratio"].get<double>(), lo);
}

TEST(CompareTuned, TheSummaryCountsOnlyFeasibleEvaluationsAndABandNeverEnteredLoses) {
  sim::CompareRecord p;
  p.iae_e1 = 0.1;
  p.band_1pct_s = 0.3;
  TuneResult r;
  r.objective = "band_1pct_s";
  TuneEvaluation never, faster, infeasible;
  never.ok = never.feasible = true;  // band never entered: the proposed method wins, no ratio
  faster.ok = faster.feasible = true;
  faster.band_1pct_s = 0.15;
  infeasible.ok = true;  // over the effort: not counted
  infeasible.band_1pct_s = 0.01;
  r.evaluated = {never, faster, infeasible};
  const nlohmann::json s = evaluated_summary(r, p);
  EXPECT_EQ(s["feasible"].get<long>(), 2);
  EXPECT_EQ(s["proposed_wins"].get<long>(), 1);
  EXPECT_DOUBLE_EQ(s["ratio_min"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(s["ratio_max"].get<double>(), 0.5);
  r.evaluated = {infeasible};
  EXPECT_TRUE(evaluated_summary(r, p)["ratio_min"].is_null());
}
