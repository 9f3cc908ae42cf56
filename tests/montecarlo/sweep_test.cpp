// Tests of the sweep infrastructure on a synthetic model (no simulator):
// samplers, deterministic thread pool, CSV round trip, shards and merge.
#include "montecarlo/sweep.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include "montecarlo/checks.hpp"
#include "montecarlo/merge.hpp"
#include "src/core/error.hpp"

namespace mc = ftaudit::montecarlo;

namespace {

mc::Model synthetic_model() {
  mc::Model m;
  m.set_keys = {"init.x1", "init.x2"};
  m.metric_names = {"margin_e1", "margin_e2", "settle_1pct_s", "min_inter_event_s"};
  m.map = [](const std::vector<double>& c) { return std::vector<double>{c[0], c[1] * 0.5}; };
  m.evaluate = [](const std::vector<double>& s) {
    mc::SampleResult r;
    r.metrics = {0.9 - std::abs(s[0]), 6.0 - std::abs(s[1]), 1.0 + std::sin(s[0] * 7.0) * 0.1,
                 0.01 + std::abs(std::cos(s[1]))};
    return r;
  };
  return m;
}

mc::SweepConfig config(mc::SamplerKind kind, std::uint64_t n) {
  mc::SweepConfig c;
  c.n = n;
  c.sampler = kind;
  c.seed = 42;
  c.space.coords = {{"e1", -0.8, 0.8}, {"e2", -5.0, 5.0}};
  return c;
}

std::string csv_of(const mc::SweepTable& t) {
  std::ostringstream os;
  mc::write_csv(os, t);
  return os.str();
}

std::filesystem::path tmpdir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("ftaudit_mc_test_" + name);
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace

TEST(Sweep, CsvAndSummaryAreByteIdenticalAtOneAndTwoThreads) {
  for (auto kind : {mc::SamplerKind::uniform, mc::SamplerKind::lhs, mc::SamplerKind::sobol}) {
    auto c = config(kind, 3001);
    c.threads = 1;
    const auto a = mc::run_sweep(c, synthetic_model());
    c.threads = 2;
    const auto b = mc::run_sweep(c, synthetic_model());
    EXPECT_EQ(csv_of(a.table), csv_of(b.table));
    EXPECT_EQ(mc::summarize(a.table, {}).dump(), mc::summarize(b.table, {}).dump());
    EXPECT_EQ(a.table.rows.size(), 3001U);
  }
}

TEST(Sweep, ShardsMergedEqualTheWholeRun) {
  const auto root = tmpdir("merge");
  auto c = config(mc::SamplerKind::lhs, 1000);
  c.threads = 2;
  const auto whole = mc::run_sweep(c, synthetic_model());
  mc::write_sweep_dir((root / "whole").string(), whole.table, mc::sweep_json(c, {{"m", 1}}), "x = 1\n");
  std::vector<std::string> dirs;
  for (std::uint64_t k : {2ULL, 0ULL, 1ULL}) {  // any order
    auto ck = c;
    ck.shard = mc::Shard{k, 3};
    ck.threads = 1;
    const auto part = mc::run_sweep(ck, synthetic_model());
    const auto d = (root / ("s" + std::to_string(k))).string();
    mc::write_sweep_dir(d, part.table, mc::sweep_json(ck, {{"m", 1}}), "x = 1\n");
    dirs.push_back(d);
  }
  const auto merged = mc::merge_sweeps(dirs);
  mc::write_sweep_dir((root / "merged").string(), merged.table, merged.sweep, merged.scenario_toml);
  for (const char* f : {"samples.csv", "sweep.json", "scenario.toml"})
    EXPECT_EQ(mc::read_text_file((root / "whole" / f).string()), mc::read_text_file((root / "merged" / f).string()))
        << f;
  EXPECT_EQ(mc::summarize(merged.table, {}).dump(), mc::summarize(whole.table, {}).dump());
  // A missing shard is refused.
  dirs.pop_back();
  EXPECT_THROW(mc::merge_sweeps(dirs), ftaudit::InvalidParameter);
  std::filesystem::remove_all(root);
}

TEST(Sweep, ShardParsingRejectsMalformedSlices) {
  EXPECT_EQ(mc::Shard::parse("2/5").index, 2U);
  for (const char* bad : {"5/5", "1", "a/2", "-1/3", "1/0", "1/2x"})
    EXPECT_THROW(mc::Shard::parse(bad), ftaudit::InvalidParameter) << bad;
  const mc::Shard s{1, 3};
  EXPECT_EQ(s.begin(10), 3U);
  EXPECT_EQ(s.end(10), 6U);
}

TEST(Summary, ReportsViolationsWorstMarginsAndSettlingStatistics) {
  auto c = config(mc::SamplerKind::sobol, 512);
  c.space.coords[0] = {"e1", -1.0, 1.0};  // beyond the synthetic barrier 0.9
  const auto run = mc::run_sweep(c, synthetic_model());
  const auto s = mc::summarize(run.table, {});
  EXPECT_GT(s["violations"].get<int>(), 0);
  EXPECT_LT(s["worst_margin_e1"].get<double>(), 0.0);
  EXPECT_EQ(s["checks"]["constraints"]["verdict"], "violated");
  const double lo = s["settling_time_s"]["min"], med = s["settling_time_s"]["median"], hi = s["settling_time_s"]["max"];
  EXPECT_LE(lo, med);
  EXPECT_LE(med, hi);
  auto ok = config(mc::SamplerKind::sobol, 512);
  EXPECT_EQ(mc::summarize(mc::run_sweep(ok, synthetic_model()).table, {})["checks"]["constraints"]["verdict"],
            "satisfied");
}

TEST(PoolStream, StreamedSweepEqualsTheCollectedOneAndItsSummary) {
  auto c = config(mc::SamplerKind::sobol, 3000);
  c.threads = 2;
  const auto collected = mc::run_sweep(c, synthetic_model());
  mc::SweepTable streamed = collected.table;
  streamed.rows.clear();
  mc::SummaryAccumulator acc(collected.table, {});
  const auto run = mc::run_sweep(c, synthetic_model(), {}, [&](mc::SampleRecord&& r) {
    acc.add(r);
    streamed.rows.push_back(std::move(r));
  });
  EXPECT_TRUE(run.table.rows.empty());
  EXPECT_EQ(run.rows, 3000U);
  std::ostringstream a, b;
  mc::write_csv(a, collected.table);
  mc::write_csv(b, streamed);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(acc.finish().dump(), mc::summarize(collected.table, {}).dump());
}
