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

// the stated upper bounds of the arm's widths at 0.2 s (cheap settings; the measured widths are
// below them by a margin, CHANGELOG.md)
constexpr double kArmWidthX1 = 1e-7, kArmWidthX2 = 1e-6, kArmWidthDtilde = 1e-7;

sim::RunResult reference(sim::TriggerMode mode, double t_end, sim::Example example = sim::Example::numerical) {
  sim::Scenario s = sim::default_scenario(example);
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

reach::CertifyOptions cheap_options(sim::TriggerMode mode, double t_end) {
  reach::CertifyOptions o;
  o.t_end = t_end;
  o.trigger = mode;
  o.order = 10;
  o.substeps = 8;
  o.observer_substeps = 100;  // cheaper than the defaults; 0.2 s is certified either way
  return o;
}

/// The samples of r's tube whose enclosure of x1, x2 or d~ misses the reference ref (widened by
/// the reference's own error, rtol 1e-12 over a few hundred steps).
long misses(const reach::CertifyResult& r, const sim::RunResult& ref, bool report) {
  // the reference's output grid is the sampling grid (output_dt = Ts): point k is sample k
  EXPECT_GE(ref.trajectory.t.size(), r.tube.size());
  const double tol = 1e-8;
  long n = 0;
  for (const auto& b : r.tube) {
    const auto k = static_cast<std::size_t>(b.sample);
    if (k >= ref.trajectory.t.size()) break;
    EXPECT_NEAR(ref.trajectory.t[k], static_cast<double>(b.sample) / 100.0, 1e-12);
    const double dtilde = ref.trajectory.d[k] - ref.trajectory.dhat[k];
    const bool in1 = near_in(ref.trajectory.x1[k], b.x1, tol), in2 = near_in(ref.trajectory.x2[k], b.x2, tol),
               in3 = near_in(dtilde, b.dtilde, tol);
    if (report) {
      EXPECT_TRUE(in1) << "sample " << k << " x1 " << ref.trajectory.x1[k] << " not in " << ia::to_string(b.x1);
      EXPECT_TRUE(in2) << "sample " << k << " x2 " << ref.trajectory.x2[k] << " not in " << ia::to_string(b.x2);
      EXPECT_TRUE(in3) << "sample " << k << " d~ " << dtilde << " not in " << ia::to_string(b.dtilde);
    }
    n += !(in1 && in2 && in3);
  }
  return n;
}

void contains_the_reference(sim::TriggerMode mode, double t_end, sim::Example example = sim::Example::numerical) {
  const reach::CertifyResult r = reach::certify_example(example, cheap_options(mode, t_end));
  ASSERT_TRUE(r.reached_t_end) << r.stop_cause << ": " << r.stop_detail;
  EXPECT_GT(r.min_margin_e1, 0.0);
  EXPECT_GT(r.min_margin_e2, 0.0);
  const sim::RunResult ref = reference(mode, t_end, example);
  ASSERT_GE(ref.trajectory.t.size(), r.tube.size());
  EXPECT_EQ(misses(r, ref, true), 0);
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

TEST(CertifiedLoop, RobotArmAetmEnclosuresContainTheReferenceRunAndItsEvents) {
  contains_the_reference(sim::TriggerMode::aetm, 0.2, sim::Example::robot_arm);
}

TEST(CertifiedLoop, RobotArmFixedThresholdEnclosuresContainTheReferenceRunAndItsEvents) {
  contains_the_reference(sim::TriggerMode::fixed, 0.2, sim::Example::robot_arm);
}

TEST(CertifiedLoop, RobotArmWidthsAt02sAreWithinTheirStatedBounds) {
  // the stated upper bounds of the enclosures' widths at 0.2 s (docs/certify.md, cheap settings)
  for (const auto mode : {sim::TriggerMode::aetm, sim::TriggerMode::fixed}) {
    const reach::CertifyResult r = reach::certify_example(sim::Example::robot_arm, cheap_options(mode, 0.2));
    ASSERT_TRUE(r.reached_t_end) << r.stop_cause << ": " << r.stop_detail;
    EXPECT_LT(ia::width(r.x1), kArmWidthX1) << sim::to_string(mode);
    EXPECT_LT(ia::width(r.x2), kArmWidthX2) << sim::to_string(mode);
    EXPECT_LT(ia::width(r.dtilde), kArmWidthDtilde) << sim::to_string(mode);
    EXPECT_GT(ia::width(r.x2), 0.0);  // an enclosure, not a point
  }
}

TEST(CertifiedLoop, TwinTheArmCertifiedWithItsGravityTermMovedMissesTheReference) {
  // the mutated twin: the arm's loop certified (soundly) for mgl 1 % off the scenario's; the
  // containment check above must reject it against the reference of the true arm
  sim::Scenario s = sim::default_scenario(sim::Example::robot_arm);
  s.plant.mgl = 9.8 * 1.01;
  const reach::CertifyResult r = reach::certify_scenario(s, cheap_options(sim::TriggerMode::aetm, 0.2));
  ASSERT_GT(r.samples, 5) << r.stop_cause;
  const sim::RunResult ref = reference(sim::TriggerMode::aetm, 0.2, sim::Example::robot_arm);
  EXPECT_GT(misses(r, ref, false), 0);
}

TEST(CertifiedLoop, TwinTheNumericalPlantFromTheArmsStateMissesTheArmsReference) {
  // the other twin: the numerical example's f_i, g_i in place of the arm's, from the arm's state
  sim::Scenario s = sim::default_scenario(sim::Example::robot_arm);
  s.example = sim::Example::numerical;
  const reach::CertifyResult r = reach::certify_scenario(s, cheap_options(sim::TriggerMode::aetm, 0.2));
  ASSERT_GT(r.samples, 5) << r.stop_cause;
  const sim::RunResult ref = reference(sim::TriggerMode::aetm, 0.2, sim::Example::robot_arm);
  EXPECT_GT(misses(r, ref, false), 0);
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
  s.plant.f1_scale = 2;  // the truth's mismatch is modelled
  EXPECT_EQ(reach::uncertifiable_key(s, true), "");
  sim::Scenario f = s;
  f.plant.sign_flips = 2;
  EXPECT_EQ(reach::uncertifiable_key(f, true), "plant.sign_flips = 2");
  sim::Scenario c = s;
  c.example = sim::Example::chain;
  EXPECT_EQ(reach::uncertifiable_key(c, true), "example = chain");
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

TEST(CertifiedLoop, UncertifiableKeyAcceptsTheRobotArmAndItsParameters) {
  sim::Scenario s = sim::default_scenario(sim::Example::robot_arm);
  EXPECT_EQ(reach::uncertifiable_key(s, false), "");
  s.sim.monitor = sim::Monitor::sampled;
  s.plant.mgl = 9.0;
  s.plant.J = 0.6;
  s.plant.g2_scale = 1.2;
  s.init.x1 = 0.3;
  EXPECT_EQ(reach::uncertifiable_key(s, true), "");
  sim::Scenario r = s;
  r.reference.omega = 2;
  EXPECT_EQ(reach::uncertifiable_key(r, true), "reference.omega = 2");
  sim::Scenario o = s;
  o.observer.form = sim::ObserverForm::implementable;
  EXPECT_NE(reach::uncertifiable_key(o, true), "");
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
