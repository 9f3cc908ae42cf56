#include "src/sim/output_schedule.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ftaudit::sim {
namespace {

std::vector<double> instants(OutputSchedule sc) {
  std::vector<double> out;
  while (!sc.finished()) {
    const double tq = sc.next();
    const bool o = sc.is_output(tq), s = sc.is_sample(tq);
    sc.reach(tq);
    if (o) sc.output_done();
    if (s) sc.sample_done();
    out.push_back(tq);
  }
  return out;
}

TEST(OutputSchedule, GivesTheGridTheSamplesAndTEndOnceEachInTimeOrder) {
  const auto t = instants(OutputSchedule(0.5, 0.2, 1.0, true));
  const std::vector<double> want = {0.2, 0.4, 0.5, 0.6000000000000001, 0.8, 1.0};
  EXPECT_EQ(t, want);
}

TEST(OutputSchedule, WithoutSamplingOnlyTheGridAndTEnd) {
  const auto t = instants(OutputSchedule(0.3, 0.2, 1.0, false));
  const std::vector<double> want = {0.3, 0.6, 0.8999999999999999, 1.0};
  EXPECT_EQ(t, want);
}

TEST(Grid, IndexesInsteadOfAccumulating) {
  Grid g(0.1, 1.0);
  EXPECT_EQ(g.n, 10);
  g.j = 7;
  EXPECT_EQ(g.next(), 7 * 0.1);  // not 0.1 + 0.1 + ...
}

}  // namespace
}  // namespace ftaudit::sim
