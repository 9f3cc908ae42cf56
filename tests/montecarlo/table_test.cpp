// montecarlo/table.cpp: the sweep table and its CSV.
#include "montecarlo/table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "src/core/error.hpp"

namespace mc = ftaudit::montecarlo;

namespace {
std::string csv_of(const mc::SweepTable& t) {
  std::ostringstream os;
  mc::write_csv(os, t);
  return os.str();
}
}  // namespace

TEST(Table, NumbersRoundTripExactlyThroughTheCsv) {
  mc::SweepTable t;
  t.set_keys = {"init.x1"};
  t.coord_names = {"e1"};
  t.metric_names = {"m", "undefined", "never"};
  t.rows.push_back({3, {0.1}, {1.0 / 3.0}, {std::nextafter(1.0, 2.0), std::nan(""), HUGE_VAL}, "ok"});
  t.rows.push_back({5, {-2.5e-300}, {-0.0}, {5e-324, 1e308, -HUGE_VAL}, "solver_failure"});
  const std::string text = csv_of(t);
  EXPECT_NE(text.find("index,set:init.x1,coord:e1,m,undefined,never,status\n"), std::string::npos);
  std::istringstream is(text);
  const auto back = mc::read_csv(is, "mem");
  EXPECT_EQ(csv_of(back), text);
  EXPECT_EQ(back.rows[0].metrics[0], std::nextafter(1.0, 2.0));
  EXPECT_TRUE(std::isnan(back.rows[0].metrics[1]));
  EXPECT_TRUE(std::isinf(back.rows[0].metrics[2]));
  EXPECT_EQ(back.rows[1].metrics[0], 5e-324);
}

TEST(Table, MalformedCsvIsRejectedAsInvalidInput) {
  std::istringstream bad1("index,set:a,status\n0,abc,ok\n");
  EXPECT_THROW(mc::read_csv(bad1, "bad1"), ftaudit::InvalidParameter);
  std::istringstream bad2("index,set:a,status\n0,1\n");
  EXPECT_THROW(mc::read_csv(bad2, "bad2"), ftaudit::InvalidParameter);
  std::istringstream bad3("foo,status\n");
  EXPECT_THROW(mc::read_csv(bad3, "bad3"), ftaudit::InvalidParameter);
}
