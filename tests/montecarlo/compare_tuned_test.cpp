// The tuned-at-equal-effort protocol (montecarlo/compare_tuned.hpp).
#include "montecarlo/compare_tuned.hpp"

#include <gtest/gtest.h>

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
