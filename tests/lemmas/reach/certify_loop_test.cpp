// Tests of the certified sampled loop (lemmas/reach/certify_loop.hpp): over a short horizon the
// enclosures contain a tight reference run of the simulator (sampled monitoring, CVODE at
// rtol 1e-12) at every sample, the certified events are the simulator's, the barrier margins are
// proved positive; on a longer horizon certification stops with a named cause and, for an
// undecided trigger, a condition enclosure that contains 0.
#include <gtest/gtest.h>

#include <cmath>

#include "lemmas/reach/certify_loop.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/simulate.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace reach = ftaudit::lemmas::reach;
namespace sim = ftaudit::sim;

namespace {

sim::RunResult reference(sim::TriggerMode mode, double t_end) {
  sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  s.sim.monitor = sim::Monitor::sampled;
  s.trigger.mode = mode;
  s.sim.t_end = t_end;
  s.sim.rtol = 1e-12;
  s.sim.atol = 1e-14;
  return sim::simulate(s);
}

/// x in X widened by tol on each side.
bool near_in(double x, const ia::Interval& X, double tol) {
  return x >= X.lower() - tol && x <= X.upper() + tol;
}

void contains_the_reference(sim::TriggerMode mode, double t_end) {
  reach::CertifyOptions o;
  o.t_end = t_end;
  o.trigger = mode;
  o.order = 10;
  o.substeps = 8;
  o.observer_substeps = 100;  // cheaper than the defaults; 0.2 s is certified either way
  const reach::CertifyResult r = reach::certify_numerical(o);
  ASSERT_TRUE(r.reached_t_end) << r.stop_cause << ": " << r.stop_detail;
  EXPECT_GT(r.min_margin_e1, 0.0);
  EXPECT_GT(r.min_margin_e2, 0.0);
  const sim::RunResult ref = reference(mode, t_end);
  // the reference's output grid is the sampling grid (output_dt = Ts): point k is sample k
  ASSERT_GE(ref.trajectory.t.size(), r.tube.size());
  const double tol = 1e-8;  // the reference's own error (rtol 1e-12, a few hundred steps)
  for (const auto& b : r.tube) {
    const auto k = static_cast<std::size_t>(b.sample);
    EXPECT_NEAR(ref.trajectory.t[k], static_cast<double>(b.sample) / 100.0, 1e-12);
    EXPECT_TRUE(near_in(ref.trajectory.x1[k], b.x1, tol)) << "sample " << k << " x1 " << ref.trajectory.x1[k];
    EXPECT_TRUE(near_in(ref.trajectory.x2[k], b.x2, tol)) << "sample " << k << " x2 " << ref.trajectory.x2[k];
    const double dtilde = ref.trajectory.d[k] - ref.trajectory.dhat[k];
    EXPECT_TRUE(near_in(dtilde, b.dtilde, tol)) << "sample " << k << " d~ " << dtilde;
  }
  // the certified events are the reference's (instants and count, before t_end)
  std::size_t n = 0;
  for (const auto& e : ref.events)
    if (e.t < t_end - 1e-9) ++n;
  ASSERT_EQ(r.events.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(ref.events[i].t, r.events[i].t, 1e-12) << "event " << i;
    EXPECT_TRUE(near_in(ref.events[i].u, r.events[i].u, 1e-6)) << "event " << i << " u " << ref.events[i].u;
  }
}

}  // namespace

TEST(CertifiedLoop, AetmEnclosuresContainTheReferenceRunAndItsEvents) {
  contains_the_reference(sim::TriggerMode::aetm, 0.2);
}

TEST(CertifiedLoop, FixedThresholdEnclosuresContainTheReferenceRunAndItsEvents) {
  contains_the_reference(sim::TriggerMode::fixed, 0.2);
}

TEST(CertifiedLoop, StopsWithANamedCauseAndTheUndecidedConditionContainsZero) {
  reach::CertifyOptions o;
  o.t_end = 1.0;
  o.order = 10;
  o.substeps = 8;
  o.observer_substeps = 20;  // cheaper, wider: stops earlier (0.72 s), still with a decision
  const reach::CertifyResult r = reach::certify_numerical(o);
  ASSERT_FALSE(r.reached_t_end);
  EXPECT_FALSE(r.stop_cause.empty());
  EXPECT_GT(r.samples, 10);
  EXPECT_NEAR(r.horizon, static_cast<double>(r.samples) / 100.0, 1e-12);
  if (r.stop_cause == "undecided_trigger") {
    EXPECT_TRUE(ia::zero_in(r.stop_condition)) << ia::to_string(r.stop_condition);
  }
}

namespace {

/// Sample 32 of `ftaudit sweep --example numerical --n 40 --sampler sobol --seed 1 --monitor
/// sampled`: e1(0) = -0.878 near -ka1; the simulator stops at t = 0.00113 s with e2 at its barrier.
sim::Scenario sweep_violator() {
  sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  s.sim.monitor = sim::Monitor::sampled;
  s.init.x1 = -0.87832358736922012;
  s.init.x2 = 31.729162407192533;
  s.init.dhat = -0.88212011962596915;
  return s;
}

reach::CertifyOptions cheap(double t_end) {
  reach::CertifyOptions o;
  o.t_end = t_end;
  o.order = 10;
  o.substeps = 8;
  o.observer_substeps = 100;
  return o;
}

}  // namespace

TEST(CertifiedLoop, ProvesTheBarrierViolationOfASweepSampleNoEarlierThanTheSimulatorsCrossing) {
  const sim::Scenario s = sweep_violator();
  ASSERT_EQ(reach::uncertifiable_key(s, true), "");
  const reach::CertifyResult r = reach::certify_scenario(s, cheap(0.05));
  ASSERT_TRUE(r.violation_proved) << r.stop_cause << ": " << r.stop_detail;
  EXPECT_EQ(r.stop_cause, "barrier_violated");
  EXPECT_LT(r.violation.margin.upper(), 0.0);
  EXPECT_FALSE(r.violation.barrier.empty());
  EXPECT_FALSE(r.reached_t_end);
  EXPECT_LE(r.horizon, r.violation.t.lower());
  // the reference: the simulator's own run from that state reaches the barrier first (a violation
  // cannot be proved before the true trajectory gets there)
  sim::Scenario ref = s;
  ref.sim.t_end = 0.05;
  ref.sim.rtol = 1e-12;
  ref.sim.atol = 1e-14;
  const sim::RunResult rr = sim::simulate(ref);
  ASSERT_FALSE(rr.summary.constraints_ok);
  EXPECT_GE(r.violation.t.upper(), rr.summary.t_final - 1e-9) << ia::to_string(r.violation.t);
}

TEST(CertifiedLoop, TwinACleanSampleOfTheSameSweepIsNoProvedViolation) {
  // the twin: sample 0 of the same sweep (e1(0) = 0.82, e2(0) = -1.28; the simulator keeps it
  // inside both barriers) must not be a proved violation; a checker that "proves" one whatever
  // the trajectory does would
  sim::Scenario s = sweep_violator();
  s.init.x1 = 0.82014516263077986;
  s.init.x2 = -11.773830205669251;
  s.init.dhat = -0.28837011962596915;
  const reach::CertifyResult r = reach::certify_scenario(s, cheap(0.05));
  EXPECT_FALSE(r.violation_proved) << r.stop_detail;
  EXPECT_GT(r.samples, 0) << r.stop_cause << ": " << r.stop_detail;
}

TEST(CertifiedLoop, UncertifiableKeysAreNamedAndTheSimulatorsNumericsAreAccepted) {
  sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  EXPECT_EQ(reach::uncertifiable_key(s, false), "");
  EXPECT_EQ(reach::uncertifiable_key(s, true), "sim.monitor = continuous");
  s.sim.monitor = sim::Monitor::sampled;
  s.sim.rtol = 1e-6;
  s.sim.t_end = 3;
  s.init.x1 = 0.5;
  s.barrier.kb2 = 7;
  EXPECT_EQ(reach::uncertifiable_key(s, true), "");
  sim::Scenario f = s;
  f.plant.f1_scale = 2;
  EXPECT_EQ(reach::uncertifiable_key(f, true), "plant.f1_scale = 2");
  sim::Scenario t = s;
  t.trigger.mode = sim::TriggerMode::ttm;
  EXPECT_EQ(reach::uncertifiable_key(t, true), "trigger.mode = ttm");
  sim::Scenario r = s;
  r.reference.amplitude = 2;
  EXPECT_EQ(reach::uncertifiable_key(r, true), "reference.amplitude = 2");
  sim::Scenario d = s;
  d.control.design = sim::Design::rbfnn;  // another design: its own keys appear, named first or the design
  EXPECT_NE(reach::uncertifiable_key(d, true), "");
}

TEST(CertifiedBoxes, ATinyBoxAroundThePapersInitialStateIsCertifiedSafeOver02s) {
  // e2(0) of the paper's state from the simulator (x2(0) - alpha_1(x1(0), 0))
  const sim::RunResult ref = reference(sim::TriggerMode::aetm, 0.05);
  const double e2 = ref.trajectory.e2[0];
  reach::BoxOptions b;
  b.e1 = ia::Interval(0.6 - 1e-9, 0.6 + 1e-9);
  b.e2 = ia::Interval(e2 - 1e-9, e2 + 1e-9);
  b.max_depth = 2;
  b.max_boxes = 8;
  const sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  const auto leaves = reach::certify_boxes(s, cheap(0.2), b);
  ASSERT_FALSE(leaves.empty());
  double area = 0.0;
  for (const auto& l : leaves) {
    EXPECT_EQ(l.outcome, reach::BoxOutcome::safe) << l.cause << ": " << l.detail;
    area += ia::width(l.e1) * ia::width(l.e2);
  }
  EXPECT_NEAR(area, ia::width(b.e1) * ia::width(b.e2), 1e-30);  // the leaves tile the box
}

TEST(CertifiedBoxes, ABoxAroundASweepViolatorHasViolatingAndNoSafeBoxes) {
  const sim::Scenario s = sim::default_scenario(sim::Example::numerical);
  reach::BoxOptions b;  // sample 32 of the 40-sample sweep: e1(0) = -0.8783, e2(0) = 1.8756
  b.e1 = ia::Interval(-0.87832358736922012 - 1e-8, -0.87832358736922012 + 1e-8);
  b.e2 = ia::Interval(1.8755552060211533 - 1e-8, 1.8755552060211533 + 1e-8);
  b.dhat = ia::Interval(-0.88212011962596915);
  b.max_depth = 2;
  b.max_boxes = 8;
  const auto leaves = reach::certify_boxes(s, cheap(0.05), b);
  long violating = 0;
  for (const auto& l : leaves) {
    EXPECT_NE(l.outcome, reach::BoxOutcome::safe);
    violating += l.outcome == reach::BoxOutcome::violating;
  }
  EXPECT_GT(violating, 0);
}
