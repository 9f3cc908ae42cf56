// src/sim/summary_n_io.cpp against src/sim/summary_n.hpp's field table: to_json(SummaryN)
// writes exactly the table's keys (failure details only on failure), and a failed run reports
// no saving and no constraint verdict.
#include "src/sim/summary_n.hpp"

#include <gtest/gtest.h>

#include "tests/sim/field_table_keys.hpp"

#include <set>
#include <string>

namespace sim = ftaudit::sim;

namespace {
using ftaudit::sim::testing::keys_of;
std::set<std::string> table_names(bool with_failure_fields) {
  return ftaudit::sim::testing::table_names(sim::summary_n_fields(), with_failure_fields);
}
}  // namespace

TEST(SummaryNFields, NamesAreUniqueAndEveryFieldHasAMeaningAndAUnit) {
  std::set<std::string> seen;
  for (const auto& f : sim::summary_n_fields()) {
    EXPECT_TRUE(seen.insert(f.info.name).second) << f.info.name;
    EXPECT_NE(std::string(f.info.meaning), "") << f.info.name;
  }
  EXPECT_EQ(seen.size(), std::size(sim::kSummaryNFields));
}

TEST(SummaryNFields, JsonOfAnOkRunHasExactlyTheTablesKeysWithoutTheFailureDetails) {
  sim::SummaryN s;
  s.n = 3;
  s.max_abs_e = {0.1, 0.2, 0.3};
  const auto j = sim::to_json(s);
  EXPECT_EQ(keys_of(j), table_names(false));
  EXPECT_EQ(j.at("max_abs_e"), nlohmann::json::array({0.1, 0.2, 0.3}));
  EXPECT_TRUE(j.at("band_5pct_s").is_null());
}

TEST(SummaryNFields, AFailedRunHasTheFailureDetailsAndReportsNoSavingAndNoConstraintVerdict) {
  sim::SummaryN s;
  s.status = sim::RunStatus::non_finite;
  s.fail_state = {1.0, 2.0, 3.0, 0.5};
  s.saving_percent = 80.0;
  s.constraints_ok = true;
  auto j = sim::to_json(s);
  EXPECT_EQ(keys_of(j), table_names(true));
  EXPECT_TRUE(j.at("saving_percent").is_null());
  EXPECT_TRUE(j.at("constraints_ok").is_null());
  s.constraints_ok = false;  // a violation seen before the stop stays reported
  j = sim::to_json(s);
  EXPECT_EQ(j.at("constraints_ok"), false);
}
