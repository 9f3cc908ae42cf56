// src/sim/summary_io.cpp against src/sim/summary.hpp's field table: to_json(Summary) writes
// exactly the keys of kSummaryFields (failure details only on failure), nothing else.
#include "src/sim/summary.hpp"

#include <gtest/gtest.h>

#include "tests/sim/field_table_keys.hpp"

#include <set>
#include <string>

namespace sim = ftaudit::sim;

namespace {
using ftaudit::sim::testing::keys_of;
std::set<std::string> table_names(bool with_failure_fields) {
  return ftaudit::sim::testing::table_names(sim::summary_fields(), with_failure_fields);
}
}  // namespace

TEST(SummaryFields, NamesAreUniqueAndEveryFieldHasAMeaning) {
  std::set<std::string> seen;
  for (const auto& f : sim::summary_fields()) {
    EXPECT_TRUE(seen.insert(f.info.name).second) << f.info.name;
    EXPECT_NE(std::string(f.info.meaning), "") << f.info.name;
  }
  EXPECT_EQ(seen.size(), std::size(sim::kSummaryFields));
}

TEST(SummaryFields, JsonOfAnOkRunHasExactlyTheTablesKeysWithoutTheFailureDetails) {
  sim::Summary s;
  EXPECT_EQ(keys_of(sim::to_json(s)), table_names(false));
  EXPECT_FALSE(sim::to_json(s).contains("fail_t"));
}

TEST(SummaryFields, JsonOfAFailedRunAlsoHasTheFailureDetails) {
  sim::Summary s;
  s.status = sim::RunStatus::solver_failure;
  s.fail_state = {1.0, 2.0};
  const auto j = sim::to_json(s);
  EXPECT_EQ(keys_of(j), table_names(true));
  EXPECT_EQ(j.at("status"), "solver_failure");
  EXPECT_EQ(j.at("fail_state"), nlohmann::json::array({1.0, 2.0}));
}

// A run stopped early (e.g. by the Zeno guard at t = 0) reports no saving and
// no "constraints hold"; a violation seen before the stop is still reported.
TEST(SummaryFields, AFailedRunReportsNoSavingAndNoConstraintVerdict) {
  sim::Summary s;
  s.status = sim::RunStatus::zeno_guard;
  s.saving_percent = 89.95;
  s.constraints_ok = true;
  auto j = sim::to_json(s);
  EXPECT_TRUE(j.at("saving_percent").is_null());
  EXPECT_TRUE(j.at("constraints_ok").is_null());
  EXPECT_EQ(keys_of(j), table_names(true));
  s.constraints_ok = false;
  EXPECT_EQ(sim::to_json(s).at("constraints_ok"), false);
  // Twin: the same figures of a run that ended ok are reported.
  s.status = sim::RunStatus::ok;
  s.constraints_ok = true;
  j = sim::to_json(s);
  EXPECT_EQ(j.at("saving_percent"), 89.95);
  EXPECT_EQ(j.at("constraints_ok"), true);
}

TEST(SummaryFields, ValuesKeepTheirJsonTypesAndAnEmptyOptionalIsNull) {
  sim::Summary s;
  s.events = 715;
  s.min_inter_event_s = 0.25;
  s.constraints_ok = false;
  s.plant_solver = "dopri5";
  const auto j = sim::to_json(s);
  EXPECT_TRUE(j.at("events").is_number_integer());
  EXPECT_EQ(j.at("events"), 715);
  EXPECT_EQ(j.at("min_inter_event_s"), 0.25);
  EXPECT_TRUE(j.at("inter_event_p5_s").is_null());
  EXPECT_EQ(j.at("constraints_ok"), false);
  EXPECT_EQ(j.at("plant_solver"), "dopri5");
  EXPECT_EQ(j.at("status"), "ok");
}

// Mutated twin: a field dropped from the JSON (or an extra key) is caught by the key comparison.
TEST(SummaryFields, MutatedTwinJsonWithADroppedOrExtraKeyDisagreesWithTheTable) {
  auto j = sim::to_json(sim::Summary{});
  j.erase("band_1pct_s");
  EXPECT_NE(keys_of(j), table_names(false));
  j = sim::to_json(sim::Summary{});
  j["inter_event_p05_s"] = nullptr;
  EXPECT_NE(keys_of(j), table_names(false));
}
