// The comparison record and protocol (src/sim/compare.hpp).
#include "src/sim/compare.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "src/core/error.hpp"
#include "src/sim/simulate_baseline.hpp"

using namespace ftaudit::sim;

namespace {
/// A run on the grid t = 0, 0.5, ..., 10 with e1 = e1_of(t) and d = d_hat = 0.
template <class F>
RunResult on_the_grid(F e1_of) {
  RunResult r;
  Trajectory& T = r.trajectory;
  for (int k = 0; k <= 20; ++k) {
    T.t.push_back(0.5 * k);
    T.e1.push_back(e1_of(0.5 * k));
    T.d.push_back(0.0);
    T.dhat.push_back(0.0);
  }
  return r;
}
}  // namespace

TEST(CompareRecord, IntegralsOfAKnownTrajectory) {
  // e1 = 0.1 on [0, 10] (grid 0.5 s), u = 2 from t = 0 and -1 from t = 4.
  Scenario s = default_scenario(Example::numerical);
  RunResult r = on_the_grid([](double) { return 0.1; });
  r.events = {{0.0, 2.0, std::nullopt}, {4.0, -1.0, 4.0}};
  const CompareRecord c = compare_record("proposed", s, r);
  EXPECT_DOUBLE_EQ(c.iae_e1, 1.0);
  EXPECT_DOUBLE_EQ(c.itae_e1, 5.0);  // 0.1 * 10^2 / 2
  ASSERT_TRUE(c.rms_e1_5_20s.has_value());
  EXPECT_DOUBLE_EQ(*c.rms_e1_5_20s, 0.1);
  EXPECT_DOUBLE_EQ(c.int_u2, 4.0 * 4.0 + 1.0 * 6.0);
  EXPECT_DOUBLE_EQ(c.tv_u, 3.0);
  EXPECT_DOUBLE_EQ(c.max_abs_u, 2.0);
  EXPECT_EQ(c.updates, 2);
  EXPECT_DOUBLE_EQ(c.max_abs_e1_after_1s, 0.1);
  EXPECT_TRUE(c.max_abs_dtilde_after_1s.has_value());  // the proposed method estimates d
  s.control.design = Design::fts;
  EXPECT_FALSE(compare_record("fts", s, r).max_abs_dtilde_after_1s.has_value());
}

TEST(CompareRecord, TimeWeightedIntegralsWeightEachEndOfATrapezoidWithItsOwnTime) {
  // e1 = t on [0, 10] (grid 0.5 s): the trapezoids of t |e1| = t^2 exceed its integral 1000/3 by
  // (b - a) h^2 f'' / 12 = 5/12, those of e1^2 over [5, 10] exceed 875/3 by 5/24 (a constant
  // e1, as above, cannot tell which end's time weights which end's error).
  Scenario s = default_scenario(Example::numerical);
  RunResult r = on_the_grid([](double t) { return t; });
  r.events = {{0.0, 1.0, std::nullopt}};
  const CompareRecord c = compare_record("proposed", s, r);
  EXPECT_NEAR(c.iae_e1, 50.0, 1e-12);
  EXPECT_NEAR(c.itae_e1, 1000.0 / 3.0 + 5.0 / 12.0, 1e-12);
  ASSERT_TRUE(c.rms_e1_5_20s.has_value());
  EXPECT_NEAR(*c.rms_e1_5_20s, std::sqrt((875.0 / 3.0 + 5.0 / 24.0) / 5.0), 1e-12);
  EXPECT_DOUBLE_EQ(c.max_abs_e1_after_1s, 10.0);
}

TEST(CompareRecord, PairCountsABandNeverEnteredAsALoss) {
  CompareRecord p, b;
  p.method = "proposed", b.method = "rbfnn";
  p.band_1pct_s = 0.3;
  p.iae_e1 = 1.0, b.iae_e1 = 2.0;
  b.max_abs_e2 = 1.0, p.max_abs_e2 = 3.0;
  const auto j = compare_pair(p, b);
  EXPECT_EQ(j["metrics"]["band_1pct_s"]["winner"], "proposed");
  EXPECT_EQ(j["metrics"]["iae_e1"]["ratio"], 2.0);
  EXPECT_EQ(j["metrics"]["max_abs_e2"]["winner"], "baseline");
  EXPECT_EQ(j["metrics"]["band_05pct_s"]["winner"], "neither");
  EXPECT_FALSE(j["proposed_wins_every_metric"].get<bool>());
}

TEST(CompareRun, EveryMethodOfTheDocumentedProtocolIntegratesOnTheSamePlantSolver) {
  // A comparison integrates every method alike: the proposed loop's plant solver of sim.solver
  // and sim.lmm (CVODE Adams at the defaults), named in each record.
  for (const Monitor m : {Monitor::sampled, Monitor::continuous}) {
    std::string first;
    for (const char* method : {"proposed", "proposed-ttm", "rbfnn", "fts", "fteso"}) {
      Scenario s = documented_scenario(method, Example::numerical, m);
      s.sim.t_end = 0.5;
      const RunResult r = is_baseline(s.control.design) ? simulate_baseline(s).run : simulate(s);
      const CompareRecord c = compare_record(method, s, r);
      ASSERT_EQ(c.status, RunStatus::ok) << method << ": " << c.message;
      EXPECT_EQ(c.plant_solver, r.summary.plant_solver);
      EXPECT_EQ(to_json(c)["plant_solver"], c.plant_solver);
      if (first.empty()) first = c.plant_solver;
      EXPECT_EQ(c.plant_solver, first) << method << " under " << to_string(m);
    }
    EXPECT_EQ(first, "cvode-adams");
  }
}
