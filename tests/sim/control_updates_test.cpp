#include "src/sim/control_updates.hpp"

#include <gtest/gtest.h>

namespace ftaudit::sim {
namespace {

SimParams guard(int max_events, double window, long budget = 1000000) {
  SimParams p;
  p.zeno_max_events = max_events;
  p.zeno_window = window;
  p.max_events = budget;
  p.t_end = 1.0;
  p.Ts = 0.01;
  return p;
}

TEST(ControlUpdates, TheZenoGuardStopsAtTheFirstUpdateWithMoreThanMaxEventsInTheWindow) {
  const SimParams p = guard(3, 0.1);
  ControlUpdates u(p, nullptr);
  for (double t : {0.0, 0.01, 0.02}) EXPECT_FALSE(u.add(t, 1.0));
  const auto stop = u.add(0.03, 1.0);  // 4 updates within 0.03 s < 0.1 s
  ASSERT_TRUE(stop);
  EXPECT_NE(stop->find("Zeno guard: 4 events within 0.1 s"), std::string::npos) << *stop;
}

TEST(ControlUpdates, UpdatesSpreadWiderThanTheWindowPassTheGuard) {
  const SimParams p = guard(3, 0.1);
  ControlUpdates u(p, nullptr);
  for (int k = 0; k < 20; ++k) EXPECT_FALSE(u.add(0.05 * k, 1.0)) << k;  // 4 updates span 0.15 s
}

TEST(ControlUpdates, TheEventBudgetStopsTheRun) {
  const SimParams p = guard(200, 1e-3, 5);
  ControlUpdates u(p, nullptr);
  for (int k = 0; k < 4; ++k) EXPECT_FALSE(u.add(k, 0.0));
  ASSERT_TRUE(u.add(4.0, 0.0));
}

TEST(ControlUpdates, TheSummaryCountsUpdatesSavingAndInterEventStatistics) {
  const SimParams p = guard(200, 1e-3);
  std::vector<Event> ev;
  ControlUpdates u(p, &ev);
  for (double t : {0.0, 0.1, 0.3, 0.6}) EXPECT_FALSE(u.add(t, -2.0 * t));
  Summary S;
  u.write_to(S);
  EXPECT_EQ(S.events, 4);
  EXPECT_EQ(S.ttm_updates, 100);
  EXPECT_DOUBLE_EQ(S.saving_percent, 96.0);
  EXPECT_DOUBLE_EQ(*S.min_inter_event_s, 0.1);
  EXPECT_NEAR(*S.inter_event_p50_s, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(S.max_abs_u, 1.2);
  ASSERT_EQ(ev.size(), 4U);
  EXPECT_FALSE(ev[0].inter_event_s);
  EXPECT_NEAR(*ev[3].inter_event_s, 0.3, 1e-15);
}

}  // namespace
}  // namespace ftaudit::sim
