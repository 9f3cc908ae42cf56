// montecarlo/sim_model_n.hpp: sweeps of the order-n loop (chain, motor-arm). The admissible set
// of every error, the mapping of e_i to the scenario keys, replay of a row bit for bit, the
// constraint check over e3.. with its twin, and refusals.
#include "montecarlo/sim_model_n.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "montecarlo/checks.hpp"
#include "montecarlo/sim_model.hpp"
#include "montecarlo/sweep.hpp"
#include "src/core/error.hpp"
#include "src/core/text.hpp"
#include "src/scenario/components.hpp"
#include "src/scenario/scenario.hpp"

namespace mc = ftaudit::montecarlo;
namespace sim = ftaudit::sim;

namespace {
sim::Scenario chain(int n, double t_end) {
  auto s = sim::default_scenario(sim::Example::chain);
  mc::apply_sweep_defaults(s);
  sim::set_value(s, "plant.n", std::to_string(n));
  s.sim.t_end = t_end;
  return s;
}
std::vector<std::string> coord_names(const mc::SampleSpace& sp) {
  std::vector<std::string> v;
  for (const auto& c : sp.coords) v.push_back(c.name);
  return v;
}
}  // namespace

TEST(SimSweepN, TheAdmissibleSetHasOneErrorPerStepInsideItsBarrier) {
  const auto s = chain(4, 0.1);
  const auto sp = mc::admissible_space(s, 0.1);
  EXPECT_EQ(coord_names(sp), (std::vector<std::string>{"e1", "e2", "e3", "e4", "init.dhat"}));
  EXPECT_DOUBLE_EQ(sp.coords[2].lo, -0.9 * s.barrier.ka_hi[0]);
  EXPECT_DOUBLE_EQ(sp.coords[3].hi, 0.9 * s.barrier.kb_hi[1]);
  EXPECT_EQ(coord_names(mc::admissible_space(sim::default_scenario(sim::Example::numerical), 0.1)),
            (std::vector<std::string>{"e1", "e2", "init.dhat"}));  // order 2: unchanged
}

TEST(SimSweepN, ErrorsMapToTheInitialStateThroughTheOrderNLaws) {
  const auto s = chain(3, 0.1);
  const auto m = mc::make_sim_model(s, mc::admissible_space(s, 0.1));
  EXPECT_EQ(m.set_keys, (std::vector<std::string>{"init.x1", "init.x2", "init.e3", "init.dhat"}));
  EXPECT_EQ(m.metric_names, mc::order_n_metric_names(3));
  const auto v = m.map({0.2, -0.3, 0.4, 0.5});
  const auto L = sim::make_laws_n(s);
  sim::BacksteppingN::Values x{};  // alpha() reads x_1..x_n
  x[0] = 0.2;
  EXPECT_EQ(v[0], 0.2);  // x_d(0) = 0
  EXPECT_EQ(v[1], L.alpha(1, 0.0, x.data()) - 0.3);
  EXPECT_EQ(v[2], 0.4);
  EXPECT_EQ(v[3], 0.5);
}

TEST(SimSweepN, ARowIsReproducedByItsScenarioKeysBitForBit) {
  const auto s = chain(3, 0.2);
  const auto m = mc::make_sim_model(s, mc::admissible_space(s, 0.1));
  const auto v = m.map({0.05, 0.02, -0.01, 0.0});
  const auto r = m.evaluate(v);
  sim::Scenario replay = s;
  for (std::size_t k = 0; k < v.size(); ++k) sim::set_value(replay, m.set_keys[k], mc::format_number(v[k]));
  const auto again = mc::metrics_of_n(sim::simulate_n(replay, false), {});
  EXPECT_EQ(r.status, again.status);
  ASSERT_EQ(r.metrics.size(), again.metrics.size());
  for (std::size_t k = 0; k < r.metrics.size(); ++k) {
    if (std::isnan(r.metrics[k]) && std::isnan(again.metrics[k])) continue;
    EXPECT_EQ(r.metrics[k], again.metrics[k]) << m.metric_names[k];
  }
}

TEST(SimSweepN, AStepThreeViolationIsAViolationOfTheoremTwoAndTheTwinWithoutItsColumnMissesIt) {
  // The motor-arm from its admissible set: e3 leaves its barrier (docs/reconstruction.md, order n).
  auto s = sim::default_scenario(sim::Example::motor_arm);
  mc::apply_sweep_defaults(s);
  s.sim.t_end = 1.0;
  mc::SweepConfig cfg;
  cfg.n = 8;
  cfg.threads = 1;
  cfg.space = mc::admissible_space(s, 0.1);
  const auto run = mc::run_sweep(cfg, mc::make_sim_model(s, cfg.space));
  mc::SummaryOptions o;
  o.settle_metric = "band_1pct_s";
  const auto summary = mc::summarize(run.table, o);
  EXPECT_EQ(summary["checks"]["constraints"]["verdict"], "violated");
  ASSERT_TRUE(summary.contains("worst_margin_e3"));
  EXPECT_LE(summary["worst_margin_e3"].get<double>(), 0.0);
  EXPECT_GT(summary["worst_margin_e1"].get<double>(), 0.0);  // the violation is e3's alone
  EXPECT_GT(summary["worst_margin_e2"].get<double>(), 0.0);
  // Mutated twin: the same rows with e3's margin column not recognised (renamed) pass the
  // e1/e2 check: the verdict rests on the step-3 column.
  auto twin = run.table;
  for (auto& name : twin.metric_names)
    if (name == "margin_e3") name = "margin_x3";
  EXPECT_NE(mc::summarize(twin, o)["checks"]["constraints"]["verdict"], "violated");
}

TEST(SimSweepN, RangesOfErrorsTheExampleDoesNotHaveOrOutsideTheirBarrierAreRefused) {
  const auto s = chain(3, 0.1);
  auto sp = mc::admissible_space(s, 0.1);
  const auto field = [&](const std::string& spec) {
    try {
      mc::apply_ranges(sp, {spec}, s);
    } catch (const ftaudit::InvalidParameter& e) {
      return e.field() + ": " + e.what();
    }
    return std::string();
  };
  EXPECT_NE(field("e4=0:1").find("e1..e3"), std::string::npos);
  EXPECT_NE(field("e3=-7:1").find("(-ka3, kb3)"), std::string::npos);
  EXPECT_EQ(field("e3=-1:1"), "");
  auto sp2 = mc::admissible_space(sim::default_scenario(sim::Example::numerical), 0.1);
  EXPECT_THROW(mc::apply_ranges(sp2, {"e3=0:1"}, sim::default_scenario(sim::Example::numerical)),
               ftaudit::InvalidParameter);
}
