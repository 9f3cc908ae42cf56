// montecarlo/sim_metrics.hpp: the per-sample metric table agrees with sim_metric_names(),
// the metric columns of samples.csv and the metrics a sample carries; the docs, the report
// schema and the claim registry name only metrics (and Summary fields) that exist.
#include "montecarlo/sim_metrics.hpp"
#include "montecarlo/sim_model_n.hpp"
#include "src/sim/compare.hpp"
#include "src/sim/simulate_n.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "montecarlo/sim_model.hpp"
#include "montecarlo/sweep.hpp"
#include "montecarlo/table.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/summary.hpp"

namespace mc = ftaudit::montecarlo;
namespace sim = ftaudit::sim;

namespace {

std::string source_dir() {
  const char* d = std::getenv("FTAUDIT_SOURCE_DIR");
  return d ? d : FTAUDIT_SOURCE_DIR_FALLBACK;
}

std::string read(const std::string& rel) {
  std::ifstream in(source_dir() + "/" + rel);
  EXPECT_TRUE(in.good()) << rel;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> known_names() {
  std::set<std::string> k;
  for (const auto& f : mc::sim_metric_fields()) k.insert(f.info.name);
  for (const auto& f : sim::summary_fields()) k.insert(f.info.name);
  for (const auto& f : sim::compare_fields()) k.insert(f.info.name);    // the comparison record
  for (const auto& name : mc::order_n_metric_names(6)) k.insert(name);  // montecarlo/sim_model_n.hpp
  for (const auto& f : sim::summary_n_fields()) k.insert(f.info.name);
  return k;
}

// Words of the metric families' shape that are not metrics, each for a reason.
const std::set<std::string>& not_metrics() {
  static const std::set<std::string> s = {
      "settling_time_s",          // summary.json of a sweep: the settling-time statistics
      "zeno_window",              // sweep option (--zeno-window) echoed in sweep.json
      "zeno_max_events",          // sweep option (--zeno-max-events) echoed in sweep.json
      "zeno_guard",               // a run status
      "zeno_twin",                // configs/zeno_twin.toml
      "zeno_like_accumulation",   // an observer-sweep verdict
      "band_implied_by_theorem",  // a `bounds` output key
      "zeno_options_of",          // montecarlo/sweep_json.hpp: reads model.zeno of a sweep.json
  };
  return s;
}

/// Words of `text` shaped like a metric name (a metric family) that are neither a metric,
/// a Summary field nor a listed non-metric.
std::set<std::string> unknown_metric_words(const std::string& text) {
  static const std::regex family(
      "(margin_e[0-9]+|t_margin_e[0-9]+|max_abs_\\w+|band_\\w+|iet_\\w+|min_inter_event\\w*|inter_event_\\w+|"
      "worst_eq\\w+|observer_settling\\w*|settling_time\\w*|zeno_\\w+|min_event_jump\\w*|varpi_dot_implied\\w*|"
      "e[0-9]_transversal\\w*)");
  static const std::regex word("[A-Za-z_][A-Za-z0-9_]*");
  const auto known = known_names();
  std::set<std::string> bad;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator(); ++it) {
    const std::string w = it->str();
    if (std::regex_match(w, family) && !known.count(w) && !not_metrics().count(w)) bad.insert(w);
  }
  return bad;
}

/// `run.key` in claims.toml where `run` is a `simulate` run and `key` is not a Summary
/// field (nor "parameters", which the CLI adds).
std::set<std::string> unknown_simulate_keys(const std::string& toml) {
  std::set<std::string> runs, order_n_runs;  // order n: simulate --example chain | motor-arm
  static const std::regex run_head(R"(^\[runs\.(\w+)\])"), argv(R"(^argv\s*=\s*\["simulate")");
  std::istringstream in(toml);
  std::string line, current;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, run_head))
      current = m[1];
    else if (line.rfind('[', 0) == 0)
      current.clear();
    else if (!current.empty() && std::regex_search(line, argv))
      (line.find("\"chain\"") != std::string::npos || line.find("\"motor-arm\"") != std::string::npos ? order_n_runs
                                                                                                      : runs)
          .insert(current);
  }
  std::set<std::string> fields = {"parameters"};
  for (const auto& f : sim::summary_fields()) fields.insert(f.info.name);
  std::set<std::string> fields_n = {"parameters"};  // the order-n summary of a failed run has every key
  sim::SummaryN failed;
  failed.status = sim::RunStatus::non_finite;
  const nlohmann::json jn = sim::to_json(failed);
  for (auto it = jn.begin(); it != jn.end(); ++it) fields_n.insert(it.key());
  std::set<std::string> bad;
  static const std::regex ref(R"(\b(\w+)\.([A-Za-z_]\w*))");
  for (auto it = std::sregex_iterator(toml.begin(), toml.end(), ref); it != std::sregex_iterator(); ++it) {
    const std::string run = (*it)[1], key = (*it)[2];
    if ((runs.count(run) && !fields.count(key)) || (order_n_runs.count(run) && !fields_n.count(key)))
      bad.insert(run + "." + key);
  }
  return bad;
}

/// docs/*.md, the report schema and the claim registry.
std::vector<std::string> checked_files() {
  std::vector<std::string> f;
  for (const auto& e : std::filesystem::directory_iterator(source_dir() + "/docs"))
    if (e.path().extension() == ".md") f.push_back("docs/" + e.path().filename().string());
  std::sort(f.begin(), f.end());
  f.push_back("docs/report-schema.json");
  f.push_back("scripts/report/claims.toml");
  return f;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

}  // namespace

TEST(SimMetrics, NamesAreUniqueAndAreTheSweepsMetricNames) {
  std::set<std::string> seen;
  std::vector<std::string> names;
  for (const auto& f : mc::sim_metric_fields()) {
    EXPECT_TRUE(seen.insert(f.info.name).second) << f.info.name;
    EXPECT_NE(std::string(f.info.meaning), "") << f.info.name;
    names.emplace_back(f.info.name);
  }
  EXPECT_EQ(names, mc::sim_metric_names());
  EXPECT_EQ(names.size(), mc::kSimMetricCount);
  EXPECT_EQ(mc::sim_metric_names()[mc::column(mc::SimMetric::iet_p05_s)], "iet_p05_s");
}

TEST(SimMetrics, SamplesCsvHeaderAndEachSampleFollowTheTable) {
  auto base = sim::default_scenario(sim::Example::numerical);
  sim::set_value(base, "sim.monitor", "sampled");
  base.sim.t_end = 0.2;
  mc::SweepConfig c;
  c.n = 2;
  c.threads = 1;
  c.space = mc::admissible_space(base, 0.01);
  const auto model = mc::make_sim_model(base, c.space);
  const auto run = mc::run_sweep(c, model);
  std::ostringstream os;
  mc::write_csv(os, run.table);
  const std::string header = os.str().substr(0, os.str().find('\n'));
  std::string expected = "index";
  for (const auto& k : run.table.set_keys) expected += ",set:" + k;
  for (const auto& k : run.table.coord_names) expected += ",coord:" + k;
  for (const auto& f : mc::sim_metric_fields()) expected += std::string(",") + f.info.name;
  expected += ",status";
  EXPECT_EQ(header, expected);
  ASSERT_EQ(run.table.rows.size(), 2U);
  for (const auto& r : run.table.rows) EXPECT_EQ(r.metrics.size(), mc::kSimMetricCount);
}

TEST(SimMetrics, DocsSchemaAndClaimsNameOnlyExistingMetrics) {
  const auto files = checked_files();
  EXPECT_GE(files.size(), 8U);
  for (const auto& f : files) {
    const auto bad = unknown_metric_words(read(f));
    EXPECT_TRUE(bad.empty()) << f << " names unknown metric(s): " << *bad.begin();
  }
  const auto bad = unknown_simulate_keys(read("scripts/report/claims.toml"));
  EXPECT_TRUE(bad.empty()) << "claims.toml reads a key simulate does not write: " << *bad.begin();
}

// Mutated twins: one typo'd metric name in a doc, the schema or the registry must be caught.
TEST(SimMetrics, MutatedTwinDocWithATypodMetricNameIsCaught) {
  const auto doc = replaced(read("docs/montecarlo.md"), "min_inter_event_s", "min_inter_event_sec");
  EXPECT_EQ(unknown_metric_words(doc), std::set<std::string>{"min_inter_event_sec"});
  EXPECT_EQ(unknown_metric_words("the column `iet_p5_s`"), std::set<std::string>{"iet_p5_s"});
  EXPECT_EQ(unknown_metric_words("`max_abs_e7` and `margin_e1`"), std::set<std::string>{"max_abs_e7"});  // order <= 6
}

TEST(SimMetrics, MutatedTwinClaimsWithATypodKeyIsCaught) {
  const auto claims = read("scripts/report/claims.toml");
  EXPECT_EQ(unknown_metric_words(replaced(claims, "max_abs_varpi_dot", "max_abs_varpidot")),
            std::set<std::string>{"max_abs_varpidot"});
  EXPECT_EQ(unknown_simulate_keys(replaced(claims, "num_sampled.events", "num_sampled.event")),
            std::set<std::string>{"num_sampled.event"});
  EXPECT_EQ(unknown_simulate_keys(
                replaced(claims, "motor_arm_sampled.min_abs_e1_at_sample", "motor_arm_sampled.min_abs_e1_at_samples")),
            std::set<std::string>{"motor_arm_sampled.min_abs_e1_at_samples"});
}
