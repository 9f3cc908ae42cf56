// montecarlo/sim_model_n.hpp: sweeps of the order-n loop (chain, motor-arm). The admissible set
// of every error, the mapping of e_i to the scenario keys, replay of a row bit for bit, the
// constraint check over e3.. with its twin, and refusals.
#include "montecarlo/sim_model_n.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
  const auto again = mc::metrics_of_n(replay, sim::simulate_n(replay, false), {});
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

namespace {
// The chain of order 3 from the gentle start under continuous monitoring: the Zeno guard stops
// it at t = 0.56 s (docs/performance.md, bench_simulate's order-n rows).
sim::Scenario zeno_chain() {
  auto s = chain(3, 1.0);
  for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
           {"sim.monitor", "continuous"}, {"init.x2", "-4.31228524746027"}, {"sim.Ts", "0.001"}})
    sim::set_value(s, k, v);
  return s;
}
std::size_t column_of(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}
}  // namespace

TEST(SimSweepN, AZenoRecordGivesEveryStateOfTheOrderNRunWhereTheGuardStoppedIt) {
  const auto s = zeno_chain();
  const auto r = sim::simulate_n(s, false);
  ASSERT_EQ(r.summary.status, sim::RunStatus::zeno_guard);
  const auto m = mc::metrics_of_n(s, r, {});
  const auto names = mc::order_n_metric_names(3);
  ASSERT_EQ(m.metrics.size(), names.size());
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(m.metrics[column_of(names, "zeno_x" + std::to_string(i + 1))], r.summary.fail_state[i]) << i;
  // The summary's first Zeno record names x1 .. x3 (an order-2 table: x1 and x2).
  mc::SweepTable t;
  t.metric_names = names;
  t.rows.push_back({0, {}, {}, m.metrics, m.status});
  const auto first = mc::summarize(t, {})["checks"]["zeno"]["first"];
  for (int i = 0; i < 3; ++i) EXPECT_EQ(first["x" + std::to_string(i + 1)].get<double>(), r.summary.fail_state[i]) << i;
  EXPECT_FALSE(first.contains("x4"));
}

TEST(SimSweepN, AZenoRecordOfARunTheGuardDidNotStopGivesTheStateOfItsTrajectoryAtZenoT) {
  // A run that reached its end (the gentle start under the regularisation control.sig_eps), with
  // its update instants replaced by a burst at t = 0.5 s that the detector flags: the state is
  // the run's output row at or before the detection time.
  auto s = zeno_chain();
  sim::set_value(s, "control.sig_eps", "0.01");
  const auto rec = sim::simulate_n(s, true);
  ASSERT_EQ(rec.summary.status, sim::RunStatus::ok) << rec.summary.message;
  auto r = rec;
  r.events.assign(400, r.events.front());
  for (std::size_t k = 0; k < r.events.size(); ++k) r.events[k].t = 0.5 + 1e-7 * static_cast<double>(k);
  const auto m = mc::metrics_of_n(s, r, {});
  const auto names = mc::order_n_metric_names(3);
  const double zt = m.metrics[column_of(names, "zeno_t")];
  ASSERT_GE(zt, 0.5);
  ASSERT_LT(zt, 0.5 + 1e-4);
  const auto& tr = rec.trajectory;
  const auto k = static_cast<std::size_t>(std::upper_bound(tr.t.begin(), tr.t.end(), zt) - tr.t.begin() - 1);
  ASSERT_LT(std::abs(tr.t[k] - zt), s.sim.output_dt);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m.metrics[column_of(names, "zeno_x" + std::to_string(i + 1))], tr.x[i][k]) << i;
}
