// The contract of a run record's JSON (src/sim/record_json.hpp), run over every record with a
// field table (Summary, SummaryN): the table's names are unique and explained; an ok run writes
// exactly the table's keys without the failure details; a failed run adds them and reports no
// saving and no "constraints held" verdict (a violation seen before the stop stays false); a
// JSON with a dropped or an extra key disagrees with the table (the check can fail).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "src/sim/summary.hpp"
#include "src/sim/summary_n.hpp"
#include "tests/sim/field_table_keys.hpp"

namespace sim = ftaudit::sim;
using ftaudit::sim::testing::keys_of;

namespace {
template <class R>
struct Record;
template <>
struct Record<sim::Summary> {
  static auto fields() { return sim::summary_fields(); }
};
template <>
struct Record<sim::SummaryN> {
  static auto fields() { return sim::summary_n_fields(); }
};
template <class R>
std::set<std::string> table_names(bool with_failure_fields) {
  return ftaudit::sim::testing::table_names(Record<R>::fields(), with_failure_fields);
}
}  // namespace

template <class R>
class RunRecordJson : public ::testing::Test {};
using Records = ::testing::Types<sim::Summary, sim::SummaryN>;
TYPED_TEST_SUITE(RunRecordJson, Records);

TYPED_TEST(RunRecordJson, NamesAreUniqueAndEveryFieldHasAMeaning) {
  std::set<std::string> seen;
  std::size_t rows = 0;
  for (const auto& f : Record<TypeParam>::fields()) {
    EXPECT_TRUE(seen.insert(f.info.name).second) << f.info.name;
    EXPECT_NE(std::string(f.info.meaning), "") << f.info.name;
    ++rows;
  }
  EXPECT_EQ(seen.size(), rows);
}

TYPED_TEST(RunRecordJson, AnOkRunHasExactlyTheTablesKeysWithoutTheFailureDetails) {
  const TypeParam s{};
  const auto j = sim::to_json(s);
  EXPECT_EQ(keys_of(j), table_names<TypeParam>(false));
  EXPECT_FALSE(j.contains("fail_t"));
  EXPECT_EQ(j.at("status"), "ok");
}

// An opt-in's count (interior_roots of sim.event_checks) is written only when it is not 0, so
// the runs that do not use the option keep their files.
TYPED_TEST(RunRecordJson, AnOptInsCountIsWrittenOnlyWhenItIsNotZero) {
  TypeParam s{};
  EXPECT_FALSE(sim::to_json(s).contains("interior_roots"));
  s.interior_roots = 3;
  EXPECT_EQ(sim::to_json(s).at("interior_roots"), 3);
}

// A run stopped early (e.g. by the Zeno guard at t = 0) reports no saving and no "constraints
// hold"; a violation seen before the stop is still reported; the same figures of an ok run are.
TYPED_TEST(RunRecordJson, AFailedRunHasTheFailureDetailsAndNoSavingAndNoConstraintVerdict) {
  TypeParam s{};
  s.status = sim::RunStatus::zeno_guard;
  s.fail_state = {1.0, 2.0};
  s.saving_percent = 89.95;
  s.constraints_ok = true;
  auto j = sim::to_json(s);
  EXPECT_EQ(keys_of(j), table_names<TypeParam>(true));
  EXPECT_EQ(j.at("status"), "zeno_guard");
  EXPECT_EQ(j.at("fail_state"), nlohmann::json::array({1.0, 2.0}));
  EXPECT_TRUE(j.at("saving_percent").is_null());
  EXPECT_TRUE(j.at("constraints_ok").is_null());
  s.constraints_ok = false;
  EXPECT_EQ(sim::to_json(s).at("constraints_ok"), false);
  s.status = sim::RunStatus::ok;  // twin: an ok run reports them
  s.constraints_ok = true;
  j = sim::to_json(s);
  EXPECT_EQ(j.at("saving_percent"), 89.95);
  EXPECT_EQ(j.at("constraints_ok"), true);
}

TYPED_TEST(RunRecordJson, MutatedTwinJsonWithADroppedOrExtraKeyDisagreesWithTheTable) {
  auto j = sim::to_json(TypeParam{});
  j.erase("band_1pct_s");
  EXPECT_NE(keys_of(j), table_names<TypeParam>(false));
  j = sim::to_json(TypeParam{});
  j["inter_event_p05_s"] = nullptr;
  EXPECT_NE(keys_of(j), table_names<TypeParam>(false));
}
