// src/sim/summary_io.cpp: what only Summary's JSON has (value types, empty optionals). The
// contract every run record's JSON keeps is tests/sim/run_record_contract_test.cpp.
#include "src/sim/summary.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sim = ftaudit::sim;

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
