// Tests of the verdict logic: trend fits, independence, Zeno detection.
#include "montecarlo/checks.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>
#include <vector>

#include "montecarlo/zeno.hpp"

namespace mc = ftaudit::montecarlo;

TEST(FitLine, RecoversAnExactLine) {
  const auto f = mc::fit_line({0, 1, 2, 3}, {1, 3, 5, 7});
  EXPECT_DOUBLE_EQ(f.slope, 2.0);
  EXPECT_DOUBLE_EQ(f.intercept, 1.0);
  EXPECT_NEAR(f.r, 1.0, 1e-15);
}

TEST(Independence, ASaturatingSettlingTimeIsJudgedIndependent) {
  std::vector<double> s, t;
  for (int k = -3; k <= 9; ++k) {
    s.push_back(std::pow(10.0, k));
    t.push_back(0.4 - 0.3 * std::exp(-std::pow(10.0, k)));  // saturates at 0.4
  }
  mc::IndependenceOptions o;
  o.bound_s = 0.5;
  EXPECT_EQ(mc::judge_independence(s, t, o)["verdict"], "independent");
  o.bound_s = 0.3;
  EXPECT_EQ(mc::judge_independence(s, t, o)["verdict"], "bound_exceeded");
}

TEST(Independence, AFiniteTimeLawWhoseSettlingTimeGrowsWithTheInitialErrorFails) {
  std::vector<double> s, t;
  for (int k = -3; k <= 9; ++k) {
    s.push_back(std::pow(10.0, k));
    t.push_back(std::pow(s.back(), 0.5) / 15.0);  // T ~ s^(1 - iota), iota = 1/2
  }
  mc::IndependenceOptions o;
  o.bound_s = 1e9;
  const auto j = mc::judge_independence(s, t, o);
  EXPECT_EQ(j["verdict"], "not_independent");
  EXPECT_NEAR(j["trend"]["tail"]["slope"].get<double>(), 0.5, 1e-12);
}

TEST(Independence, AnUnsettledRunCountsAgainstIndependence) {
  EXPECT_EQ(mc::judge_independence({1, 10, 100}, {0.1, 0.1, HUGE_VAL}, {})["verdict"], "not_independent");
}

TEST(Zeno, EventsSeparatedByAFixedDwellAreNotFlagged) {
  std::vector<double> t;
  for (int k = 0; k < 5000; ++k) t.push_back(0.01 * k);
  EXPECT_FALSE(mc::detect_zeno(t).detected);
}

TEST(Zeno, GeometricallyShrinkingInterEventTimesAreFlagged) {
  std::vector<double> t{0.0};
  double tau = 0.1;
  for (int k = 0; k < 60; ++k) t.push_back(t.back() + (tau *= 0.7));
  const auto z = mc::detect_zeno(t);
  EXPECT_TRUE(z.detected);
  EXPECT_STREQ(z.rule, "geometric");
  EXPECT_LT(z.t, 0.34);  // accumulation point 0.1 * 0.7 / 0.3 = 0.233...
}

TEST(Zeno, TooManyEventsInAShortWindowAreFlagged) {
  std::vector<double> t;
  for (int k = 0; k < 300; ++k) t.push_back(1.0 + 1e-6 * k);
  const auto z = mc::detect_zeno(t);
  EXPECT_TRUE(z.detected);
  EXPECT_STREQ(z.rule, "window");
  EXPECT_NEAR(z.t, 1.0 + 200e-6, 1e-12);
}

TEST(Percentile, IgnoresUndefinedValuesAndInterpolates) {
  EXPECT_DOUBLE_EQ(mc::median({1, std::nan(""), 3}), 2.0);
  EXPECT_TRUE(std::isnan(mc::median({})));
  EXPECT_DOUBLE_EQ(mc::percentile({4, 1, 2, 3}, 0.0), 1.0);
}

namespace {
mc::SweepTable sim_like_header() {
  mc::SweepTable t;
  t.coord_names = {"e1", "e2"};
  t.metric_names = {"margin_e1", "margin_e2", "band_1pct_s", "min_inter_event_s"};
  return t;
}

// The options and table of a continuous-monitoring slice: sim_like_header plus iet_bound_s, n
// rows whose coordinates and metrics row(i, x) gives (x = sin(i * freq)); every 50th row from
// the 7th a solver failure.
template <class Row>
std::pair<mc::SummaryOptions, mc::SweepTable> continuous_slice(std::uint64_t n, double freq, Row row) {
  mc::SummaryOptions o;
  o.settle_metric = "band_1pct_s";
  o.continuous_monitoring = true;
  auto t = sim_like_header();
  t.metric_names.push_back("iet_bound_s");
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto [coords, metrics] = row(i, std::sin(double(i) * freq));
    t.rows.push_back({i, {}, coords, metrics, i % 50 == 7 ? "solver_failure" : "ok"});
  }
  return {o, t};
}
}  // namespace

TEST(Summary, AnEmptySliceIsNoEvidenceNotASuccess) {
  mc::SummaryOptions o;
  o.settle_metric = "band_1pct_s";
  const auto s = mc::summarize(sim_like_header(), o);
  EXPECT_EQ(s["samples"], 0);
  for (const char* c : {"constraints", "controller_independence", "inter_event", "zeno"}) {
    EXPECT_EQ(s["checks"][c]["verdict"], "no_samples") << c;
    EXPECT_NE(s["checks"][c]["reason"].get<std::string>().find("0 samples"), std::string::npos) << c;
  }
  // Mutated twin: one sample makes it evidence again.
  auto t = sim_like_header();
  t.rows.push_back({0, {}, {0.1, 0.2}, {0.5, 3.0, 0.3, 0.01}, "ok"});
  EXPECT_EQ(mc::summarize(t, o)["checks"]["constraints"]["verdict"], "satisfied");
}

// A run that stopped at its barrier ends with a margin of order -1e-13 (or exactly 0): that is
// a violation of Theorem 2 (1), whatever its size. A check that counts only margins below some
// tolerance erases the sweep's findings; this must catch it.
TEST(Summary, RunsStoppedAtTheBarrierWithMarginsNearZeroAreViolations) {
  mc::SummaryOptions o;
  o.settle_metric = "band_1pct_s";
  auto t = sim_like_header();
  t.rows.push_back({0, {}, {0.1, 0.2}, {-2e-13, 3.0, 0.3, 0.01}, "non_finite"});
  t.rows.push_back({1, {}, {0.1, 0.2}, {0.5, 0.0, 0.3, 0.01}, "non_finite"});
  t.rows.push_back({2, {}, {0.1, 0.2}, {0.5, 3.0, 0.3, 0.01}, "ok"});
  const auto s = mc::summarize(t, o);
  EXPECT_EQ(s["violations"], 2);
  EXPECT_EQ(s["checks"]["constraints"]["verdict"], "violated");
  EXPECT_EQ(s["checks"]["constraints"]["first_violating_samples"], nlohmann::json::array({0, 1}));
  // Mutated twin: margins of +2e-13 are inside, and no violation is counted.
  t.rows[0].metrics[0] = 2e-13;
  t.rows[1].metrics[1] = 1e-300;
  EXPECT_EQ(mc::summarize(t, o)["violations"], 0);
}

TEST(Summary, UndefinedSettlingTimesAreCountedAndExplained) {
  mc::SummaryOptions o;
  o.settle_metric = "band_1pct_s";
  auto t = sim_like_header();
  for (std::uint64_t i = 0; i < 4; ++i)
    t.rows.push_back({i, {}, {0.1 * double(i + 1), 0.2}, {0.5, 3.0, std::nan(""), 0.01}, "ok"});
  const auto s = mc::summarize(t, o);
  EXPECT_EQ(s["settling_time_s"]["undefined"], 4);
  EXPECT_EQ(s["settling_time_s"]["unsettled"], 0);
  EXPECT_NE(s["settling_time_s"]["undefined_reason"].get<std::string>().find("reference.amplitude = 0"),
            std::string::npos);
  EXPECT_EQ(s["checks"]["controller_independence"]["verdict"], "inconclusive");
  EXPECT_NE(s["checks"]["controller_independence"]["reason"].get<std::string>().find("max|x_d| = 0"),
            std::string::npos);
  // Mutated twin: defined settling times leave no undefined count.
  for (auto& r : t.rows) r.metrics[2] = 0.3 + 0.01 * double(r.index);
  EXPECT_FALSE(mc::summarize(t, o)["settling_time_s"].contains("undefined"));
}

TEST(Summary, TheAccumulatorGivesTheSameSummaryRowByRow) {
  auto [o, t] = continuous_slice(500, 1.0, [](std::uint64_t, double x) {
    return std::pair{std::vector<double>{x, 2 * x},
                     std::vector<double>{0.9 - std::abs(x), 5 - x, 0.2 + 0.1 * x * x, 0.01 + 0.001 * x, 0.005}};
  });
  mc::SummaryAccumulator acc(t, o);
  for (const auto& r : t.rows) acc.add(r);
  EXPECT_EQ(acc.rows(), 500U);
  EXPECT_EQ(acc.finish().dump(), mc::summarize(t, o).dump());
}

TEST(Summary, TheAccumulatorGivesTheSameBytesWhenItsValuesSpillToDisk) {
  auto [o, t] = continuous_slice(3000, 0.37, [](std::uint64_t i, double x) {
    return std::pair{
        std::vector<double>{x * std::pow(10.0, double(i % 7) - 3), 2 * x},
        std::vector<double>{0.9 - std::abs(x), 5 - x, i % 97 == 3 ? HUGE_VAL : 0.2 + 0.1 * x * x,
                            i % 13 == 5 ? std::nan("") : 0.01 + 0.001 * x, 0.005 + 0.001 * std::cos(double(i))}};
  });
  const std::string in_memory = mc::summarize(t, o).dump();
  for (std::size_t buffer : {1U, 2U, 999U}) {
    o.spill_buffer = buffer;
    EXPECT_EQ(mc::summarize(t, o).dump(), in_memory) << "spill buffer " << buffer;
  }
}
