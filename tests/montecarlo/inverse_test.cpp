// The inverse search's verdict (montecarlo/inverse.hpp) and its objective (falsify.hpp,
// Objective::target).
#include "montecarlo/inverse.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "montecarlo/falsify.hpp"

namespace mc = ftaudit::montecarlo;

TEST(Inverse, ANumberWithinTheToleranceIsReproducedAndOneOutsideIsNot) {
  EXPECT_EQ(mc::inverse_verdict(0.0, 0.0, 10), mc::InverseVerdict::reproduced);
  EXPECT_EQ(mc::inverse_verdict(7.15, 7.15, 10), mc::InverseVerdict::reproduced);
  EXPECT_EQ(mc::inverse_verdict(7.16, 7.15, 10), mc::InverseVerdict::not_reproduced);
  EXPECT_EQ(mc::inverse_verdict(HUGE_VAL, 7.15, 10), mc::InverseVerdict::not_reproduced);
}

TEST(Inverse, NoRunThatEndedOkIsInconclusiveNeverReproduced) {
  EXPECT_EQ(mc::inverse_verdict(std::nan(""), 1e300, 0), mc::InverseVerdict::inconclusive);
  EXPECT_EQ(mc::inverse_verdict(0.0, 1.0, 0), mc::InverseVerdict::inconclusive);
  EXPECT_EQ(mc::to_string(mc::InverseVerdict::not_reproduced), "not_reproduced");
}

TEST(Inverse, TheTargetObjectiveIsTheDistanceAndAnUndefinedMetricIsPenalised) {
  mc::SweepTable t;
  t.metric_names = {"events", "margin_e1"};
  t.rows.push_back({0, {}, {}, {700, 0.3}, "ok"});
  t.rows.push_back({1, {}, {}, {std::nan(""), 0.3}, "ok"});
  t.rows.push_back({2, {}, {}, {720, 0.3}, "ok"});
  mc::FalsifyConfig c;
  c.objective = mc::Objective::target;
  c.target_metric = "events";
  c.target = 715;
  EXPECT_EQ(mc::objective_value(c, t, t.rows[0]), 15.0);
  EXPECT_EQ(mc::objective_value(c, t, t.rows[2]), 5.0);
  EXPECT_GT(mc::objective_value(c, t, t.rows[1]), 1e100);
  EXPECT_EQ(mc::best_of(c, t).first, 2U);
}
