// src/sim/summary_n_io.cpp: what only SummaryN's JSON has (per-step arrays). The contract every
// run record's JSON keeps is tests/sim/run_record_contract_test.cpp.
#include "src/sim/summary_n.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sim = ftaudit::sim;

TEST(SummaryNFields, PerStepValuesAreArraysAndAnEmptyBandIsNull) {
  sim::SummaryN s;
  s.n = 3;
  s.max_abs_e = {0.1, 0.2, 0.3};
  const auto j = sim::to_json(s);
  EXPECT_EQ(j.at("max_abs_e"), nlohmann::json::array({0.1, 0.2, 0.3}));
  EXPECT_TRUE(j.at("band_5pct_s").is_null());
  EXPECT_EQ(j.at("n"), 3);
}
