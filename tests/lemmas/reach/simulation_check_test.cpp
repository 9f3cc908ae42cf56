// Tests of the check of the simulator's trigger decisions against the certified ones
// (lemmas/reach/simulation_check.hpp): over 0.2 s the paper's sampled run takes every certified
// decision; twins (an extra simulated event, a missing one) are flagged at their sample.
#include <gtest/gtest.h>

#include "lemmas/reach/simulation_check.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/simulate.hpp"

namespace reach = ftaudit::lemmas::reach;
namespace sim = ftaudit::sim;

namespace {

/// A certified result with `samples` decided samples and events at `fires`.
reach::CertifyResult certified(long samples, const std::vector<long>& fires) {
  reach::CertifyResult r;
  r.samples = samples;
  for (long k : fires) r.events.push_back({k, static_cast<double>(k) / 100.0, ftaudit::lemmas::ia::Interval(0.0)});
  return r;
}

std::vector<sim::Event> simulated(const std::vector<long>& fires) {
  std::vector<sim::Event> ev;
  for (long k : fires) ev.push_back({static_cast<double>(k) * 0.01, 0.0, std::nullopt});
  return ev;
}

}  // namespace

TEST(DecisionCheck, ThePapersSampledRunTakesEveryCertifiedDecisionOver02s) {
  reach::CertifyOptions o;
  o.t_end = 0.2;
  o.order = 10;
  o.substeps = 8;
  o.observer_substeps = 100;
  const reach::CertifyResult r = reach::certify_numerical(o);
  ASSERT_TRUE(r.reached_t_end) << r.stop_cause;
  sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  s.sim.monitor = sim::Monitor::sampled;
  const sim::RunResult run = sim::simulate(s);
  const reach::DecisionCheck c = reach::check_decisions(r, run.events, s.sim.Ts, run.summary.t_final);
  EXPECT_EQ(c.samples_compared, r.samples);
  EXPECT_EQ(c.first_wrong, -1);
  EXPECT_EQ(c.agreeing_events, static_cast<long>(r.events.size()));
}

TEST(DecisionCheck, EqualDecisionsAgreeOnEverySample) {
  const auto c = reach::check_decisions(certified(10, {0, 2, 5}), simulated({0, 2, 5, 12}), 0.01, 20.0);
  EXPECT_EQ(c.samples_compared, 10);
  EXPECT_EQ(c.first_wrong, -1);
  EXPECT_EQ(c.agreeing_events, 3);
}

TEST(DecisionCheck, TwinAnExtraSimulatedEventIsAWrongDecisionAtItsSample) {
  const auto c = reach::check_decisions(certified(10, {0, 2, 5}), simulated({0, 2, 3, 5}), 0.01, 20.0);
  EXPECT_EQ(c.first_wrong, 3);
  EXPECT_TRUE(c.simulated_fires);
  EXPECT_FALSE(c.certified_fires);
  EXPECT_EQ(c.agreeing_events, 2);
}

TEST(DecisionCheck, TwinAMissingSimulatedEventIsAWrongDecisionAtItsSample) {
  const auto c = reach::check_decisions(certified(10, {0, 2, 5}), simulated({0, 2}), 0.01, 20.0);
  EXPECT_EQ(c.first_wrong, 5);
  EXPECT_FALSE(c.simulated_fires);
  EXPECT_TRUE(c.certified_fires);
}

TEST(DecisionCheck, OnlySamplesTheSimulatedRunReachedAreCompared) {
  // the simulated run stopped at t = 0.04 (sample 4): the certified event at 5 is not compared
  const auto c = reach::check_decisions(certified(10, {0, 2, 5}), simulated({0, 2}), 0.01, 0.04);
  EXPECT_EQ(c.samples_compared, 5);
  EXPECT_EQ(c.first_wrong, -1);
}
