// The corrected bounds against the reference closed loop (src/sim/simulate.hpp) at
// the paper's initial state. Whichever way the truth falls, the comparison must be
// REPORTED: these tests assert that every theta gets a verdict consistent with the
// run's own numbers, and (on synthetic runs) that a run which violates a bound is
// reported as a violation and one that satisfies it as holding: they fail if the
// machinery is broken, never because the paper is wrong.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "lemmas/bounds/bound_inputs.hpp"
#include "lemmas/bounds/bounds_report.hpp"
#include "lemmas/bounds/closed_loop.hpp"

namespace ftaudit::lemmas::bounds {
namespace {

using nlohmann::json;

bool verdict_matches_numbers(const json& part, const char* bound_key, double horizon) {
  const std::string v = part.at("verdict");
  const double bound = part.at(bound_key).get<double>();
  const json& t = part.at("t_reach_s");
  if (!t.is_null() && t.get<double>() <= bound) return v == "holds";
  if (bound >= horizon) return v == "beyond_horizon";
  return v == "violated";
}

class BoundsClosedLoop : public ::testing::TestWithParam<sim::Example> {};

TEST_P(BoundsClosedLoop, ObservedSettlingIsComparedWithCorrectedT1AndTAndTheVerdictIsReported) {
  const BoundInputs in = make_inputs(GetParam(), {});
  const json report = bounds_report(in);
  const json check = closed_loop_check(in, report);
  ASSERT_EQ(check.at("run_status"), "ok") << check.dump(2);
  const double horizon = check.at("horizon_s").get<double>();
  ASSERT_EQ(check.at("checks").size(), report_thetas().size());
  bool any_violation = false;
  for (const auto& c : check.at("checks")) {
    const json& o = c.at("observer");
    const json& k = c.at("controller");
    EXPECT_TRUE(verdict_matches_numbers(o, "T1_hi_s", horizon)) << o.dump();
    EXPECT_TRUE(verdict_matches_numbers(k, "T_total_hi_s", horizon)) << k.dump();
    // The bounds used are the report's corrected ones.
    const std::string th = c.at("theta").dump();
    EXPECT_EQ(o.at("T1_hi_s").get<double>(),
              find_entry(report, "theorem1_T1", "corrected", th).at("enclosure")[1].get<double>());
    any_violation = any_violation || o.at("verdict") == "violated" ||
                    (k.at("verdict") == "violated" && k.at("precondition_ok").get<bool>());
    RecordProperty("theta_" + th + "_observer", o.at("verdict").get<std::string>());
    RecordProperty("theta_" + th + "_controller", k.at("verdict").get<std::string>());
  }
  EXPECT_EQ(check.at("verdict"), any_violation ? "finding: bound violated" : "consistent");
  RecordProperty("verdict", check.at("verdict").get<std::string>());
  std::cout << "closed loop " << check.at("example").get<std::string>() << ": "
            << check.at("verdict").get<std::string>() << '\n';
}

INSTANTIATE_TEST_SUITE_P(BothExamples, BoundsClosedLoop,
                         ::testing::Values(sim::Example::numerical, sim::Example::robot_arm),
                         [](const auto& param_info) {
                           return param_info.param == sim::Example::numerical ? "numerical" : "robot_arm";
                         });

sim::RunResult synthetic_run(double dtilde, double V, double e2) {
  sim::RunResult r;
  r.summary.status = sim::RunStatus::ok;
  r.summary.t_final = 20.0;
  r.summary.max_abs_d = 0.2;
  r.summary.max_abs_xd = 1.0;
  r.summary.max_abs_e2 = e2;
  for (int i = 0; i <= 2000; ++i) {
    auto& tr = r.trajectory;
    tr.t.push_back(0.01 * i);
    tr.d.push_back(dtilde);
    tr.dhat.push_back(0.0);
    tr.V.push_back(V);
  }
  return r;
}

TEST(BoundsClosedLoopMachinery, ARunThatNeverSettlesIsReportedAsAViolation) {
  const BoundInputs in = make_inputs(sim::Example::numerical, {});
  const json check = closed_loop_check(in, bounds_report(in), synthetic_run(0.05, 1.0, 0.1));
  for (const auto& c : check.at("checks")) {
    EXPECT_EQ(c.at("observer").at("verdict"), "violated");
    EXPECT_EQ(c.at("controller").at("verdict"), "violated");
  }
  EXPECT_EQ(check.at("verdict"), "finding: bound violated");
}

TEST(BoundsClosedLoopMachinery, ARunThatSettlesAtOnceIsReportedAsHolding) {
  const BoundInputs in = make_inputs(sim::Example::numerical, {});
  const json check = closed_loop_check(in, bounds_report(in), synthetic_run(0.0, 0.0, 0.1));
  for (const auto& c : check.at("checks")) {
    EXPECT_EQ(c.at("observer").at("verdict"), "holds");
    EXPECT_EQ(c.at("controller").at("verdict"), "holds");
    EXPECT_TRUE(c.at("controller").at("precondition_ok").get<bool>());
  }
  EXPECT_EQ(check.at("verdict"), "consistent");
}

TEST(BoundsClosedLoopMachinery, ARunThatSettlesOnlyAfterT1IsAViolationAndOneBeyondTheHorizonIsUndecided) {
  const BoundInputs in = make_inputs(sim::Example::numerical, {});
  const json report = bounds_report(in);
  sim::RunResult r = synthetic_run(0.0, 0.0, 0.1);
  for (std::size_t i = 0; i < r.trajectory.t.size(); ++i) {
    if (r.trajectory.t[i] < 5.0) r.trajectory.d[i] = 0.05;  // settles at 5 s > T1(0.25) ~ 1.08 s
  }
  const json check = closed_loop_check(in, report, r);
  EXPECT_EQ(check.at("checks")[0].at("observer").at("verdict"), "violated");
  EXPECT_EQ(check.at("verdict"), "finding: bound violated");
  // With a horizon shorter than T1 nothing can be refuted.
  sim::RunResult s = synthetic_run(0.05, 1.0, 0.1);
  s.summary.t_final = 0.1;
  const json short_check = closed_loop_check(in, report, s);
  EXPECT_EQ(short_check.at("checks")[0].at("observer").at("verdict"), "beyond_horizon");
}

TEST(BoundsClosedLoopMachinery, AFailedRunIsReportedAsRunFailedNeverAsConsistent) {
  const BoundInputs in = make_inputs(sim::Example::numerical, {});
  sim::RunResult r = synthetic_run(0.0, 0.0, 0.1);
  r.summary.status = sim::RunStatus::solver_failure;
  const json check = closed_loop_check(in, bounds_report(in), r);
  EXPECT_EQ(check.at("verdict"), "run_failed");
}

TEST(BoundsClosedLoopMachinery, ReachTimeIsTheFirstSampleFromWhichTheSignalStaysBelowTheLevel) {
  EXPECT_EQ(reach_time({0, 1, 2, 3}, {5, 0, 5, 0}, 1.0), 3.0);
  EXPECT_EQ(reach_time({0, 1, 2, 3}, {0, 0, 0, 0}, 1.0), 0.0);
  EXPECT_FALSE(reach_time({0, 1, 2, 3}, {0, 0, 0, 5}, 1.0).has_value());
  EXPECT_FALSE(reach_time({0, 1}, {0, std::nan("")}, 1.0).has_value());
}

}  // namespace
}  // namespace ftaudit::lemmas::bounds
