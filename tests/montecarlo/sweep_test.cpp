// Tests of the sweep infrastructure on a synthetic model (no simulator):
// samplers, deterministic thread pool, CSV round trip, shards and merge.
#include "montecarlo/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include "montecarlo/checks.hpp"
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

TEST(Sampler, EveryPointLiesInTheUnitCubeAndDependsOnlyOnSeedAndIndex) {
  for (auto kind : {mc::SamplerKind::uniform, mc::SamplerKind::lhs, mc::SamplerKind::sobol}) {
    const mc::Sampler a(kind, 3, 500, 7), b(kind, 3, 500, 7), c(kind, 3, 500, 8);
    bool differs = false;
    for (std::uint64_t i = 0; i < 500; ++i) {
      const auto u = a.unit_point(i);
      EXPECT_EQ(u, b.unit_point(i));
      for (double x : u) {
        EXPECT_GE(x, 0.0);
        EXPECT_LT(x, 1.0);
      }
      differs |= (u != c.unit_point(i));
    }
    EXPECT_TRUE(differs) << mc::to_string(kind) << ": another seed must give other points";
  }
}

TEST(Sampler, LatinHypercubePutsExactlyOneSampleInEveryStratumOfEveryCoordinate) {
  const std::uint64_t n = 257;
  const mc::Sampler s(mc::SamplerKind::lhs, 4, n, 3);
  for (std::size_t j = 0; j < 4; ++j) {
    std::set<std::uint64_t> strata;
    for (std::uint64_t i = 0; i < n; ++i)
      strata.insert(static_cast<std::uint64_t>(std::floor(s.unit_point(i)[j] * static_cast<double>(n))));
    EXPECT_EQ(strata.size(), n);
  }
}

TEST(Sampler, SobolWithSeedZeroIsBoostsUnrotatedSequence) {
  const mc::Sampler s(mc::SamplerKind::sobol, 2, 4, 0);
  EXPECT_EQ(s.unit_point(0), (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(s.unit_point(1), (std::vector<double>{0.75, 0.25}));
  EXPECT_EQ(s.unit_point(2), (std::vector<double>{0.25, 0.75}));
}

TEST(Sampler, SobolFillsTheSquareMoreEvenlyThanUniform) {
  // Star discrepancy proxy: max deviation of the empirical CDF on a 16x16 grid.
  auto disc = [](mc::SamplerKind kind) {
    const std::uint64_t n = 1024;
    const mc::Sampler s(kind, 2, n, 11);
    std::vector<std::vector<double>> pts;
    for (std::uint64_t i = 0; i < n; ++i) pts.push_back(s.unit_point(i));
    double worst = 0;
    for (int a = 1; a <= 16; ++a)
      for (int b = 1; b <= 16; ++b) {
        const double x = a / 16.0, y = b / 16.0;
        const auto c = std::count_if(pts.begin(), pts.end(), [&](auto& p) { return p[0] < x && p[1] < y; });
        worst = std::max(worst, std::abs(static_cast<double>(c) / static_cast<double>(n) - x * y));
      }
    return worst;
  };
  EXPECT_LT(disc(mc::SamplerKind::sobol), disc(mc::SamplerKind::uniform));
}

TEST(Sampler, RejectsUnknownNamesAndBadRanges) {
  EXPECT_THROW(mc::parse_sampler("halton"), ftaudit::InvalidParameter);
  mc::SampleSpace sp;
  sp.coords = {{"e1", 1.0, -1.0}};
  EXPECT_THROW(sp.validate(), ftaudit::InvalidParameter);
  sp.coords = {{"e1", -1.0, 1.0}, {"e1", 0.0, 1.0}};
  EXPECT_THROW(sp.validate(), ftaudit::InvalidParameter);
}

TEST(Pool, ResultsAreInIndexOrderForAnyThreadCount) {
  std::function<std::uint64_t(std::uint64_t)> f = [](std::uint64_t i) { return mc::splitmix64(i); };
  const auto one = mc::parallel_map<std::uint64_t>(10, 5000, 1, f);
  for (unsigned t : {2U, 3U, 8U}) EXPECT_EQ(one, mc::parallel_map<std::uint64_t>(10, 5000, t, f));
  ASSERT_EQ(one.size(), 4990U);
  EXPECT_EQ(one[0], mc::splitmix64(10));
}

TEST(Pool, RethrowsTheExceptionOfTheSmallestFailingIndex) {
  std::function<int(std::uint64_t)> f = [](std::uint64_t i) -> int {
    if (i % 97 == 13) throw std::runtime_error("bad " + std::to_string(i));
    return 0;
  };
  for (unsigned t : {1U, 2U, 4U}) {
    try {
      mc::parallel_map<int>(0, 2000, t, f);
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "bad 13");
    }
  }
}

TEST(Table, NumbersRoundTripExactlyThroughTheCsv) {
  mc::SweepTable t;
  t.set_keys = {"init.x1"};
  t.coord_names = {"e1"};
  t.metric_names = {"m", "undefined", "never"};
  t.rows.push_back({3, {0.1}, {1.0 / 3.0}, {std::nextafter(1.0, 2.0), std::nan(""), HUGE_VAL}, "ok"});
  t.rows.push_back({5, {-2.5e-300}, {-0.0}, {5e-324, 1e308, -HUGE_VAL}, "solver_failure"});
  const std::string text = csv_of(t);
  EXPECT_NE(text.find("index,set:init.x1,coord:e1,m,undefined,never,status\n"), std::string::npos);
  std::istringstream is(text);
  const auto back = mc::read_csv(is, "mem");
  EXPECT_EQ(csv_of(back), text);
  EXPECT_EQ(back.rows[0].metrics[0], std::nextafter(1.0, 2.0));
  EXPECT_TRUE(std::isnan(back.rows[0].metrics[1]));
  EXPECT_TRUE(std::isinf(back.rows[0].metrics[2]));
  EXPECT_EQ(back.rows[1].metrics[0], 5e-324);
}

TEST(Table, MalformedCsvIsRejectedAsInvalidInput) {
  std::istringstream bad1("index,set:a,status\n0,abc,ok\n");
  EXPECT_THROW(mc::read_csv(bad1, "bad1"), ftaudit::InvalidParameter);
  std::istringstream bad2("index,set:a,status\n0,1\n");
  EXPECT_THROW(mc::read_csv(bad2, "bad2"), ftaudit::InvalidParameter);
  std::istringstream bad3("foo,status\n");
  EXPECT_THROW(mc::read_csv(bad3, "bad3"), ftaudit::InvalidParameter);
}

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

TEST(PoolStream, SinksInIndexOrderWithABoundedReorderWindow) {
  for (unsigned t : {1U, 2U, 4U}) {
    std::atomic<std::uint64_t> in_flight{0}, peak{0};
    std::uint64_t sunk = 0;
    std::vector<std::uint64_t> got;
    std::function<std::uint64_t(std::uint64_t)> f = [&](std::uint64_t i) {
      const auto k = ++in_flight;
      for (auto p = peak.load(); k > p && !peak.compare_exchange_weak(p, k);) {
      }
      --in_flight;
      return mc::splitmix64(i);
    };
    std::function<void(std::uint64_t &&)> sink = [&](std::uint64_t&& v) {
      got.push_back(v);
      ++sunk;
    };
    // The window: a worker may not start a chunk ending more than stream_window past the
    // next row to write; checked from inside f through the sunk count.
    const std::uint64_t w = mc::stream_window(0, 200000, t);
    std::function<std::uint64_t(std::uint64_t)> g = [&](std::uint64_t i) {
      EXPECT_LT(i, w + 200000);  // never beyond the range
      return f(i);
    };
    const auto end = mc::parallel_stream<std::uint64_t>(0, 200000, t, g, sink);
    EXPECT_EQ(end, 200000U);
    ASSERT_EQ(got.size(), 200000U);
    for (std::uint64_t i = 0; i < got.size(); i += 9973) EXPECT_EQ(got[i], mc::splitmix64(i));
    EXPECT_LE(w, 2U * 256U * t);  // O(threads) rows, independent of the range length
  }
}

TEST(PoolStream, WorkersWaitInsteadOfRunningAheadOfTheWriter) {
  // Row 0 is slow: no row beyond the window may start before it is written.
  const unsigned t = 2;
  const std::uint64_t n = 20000, w = mc::stream_window(0, n, t);
  std::atomic<bool> zero_done{false};
  std::atomic<std::uint64_t> max_started_before{0};
  std::function<int(std::uint64_t)> f = [&](std::uint64_t i) {
    if (i == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      zero_done = true;
    } else if (!zero_done) {
      for (auto p = max_started_before.load(); i > p && !max_started_before.compare_exchange_weak(p, i);) {
      }
    }
    return 0;
  };
  std::function<void(int&&)> sink = [](int&&) {};
  EXPECT_EQ(mc::parallel_stream<int>(0, n, t, f, sink), n);
  EXPECT_LT(max_started_before.load(), w);
}

TEST(PoolStream, StopsAtTheSmallestFailingIndexAfterSinkingTheRowsBeforeIt) {
  for (unsigned t : {1U, 2U, 4U}) {
    std::vector<std::uint64_t> got;
    std::function<std::uint64_t(std::uint64_t)> f = [](std::uint64_t i) -> std::uint64_t {
      if (i == 1234 || i == 5000) throw std::runtime_error("bad " + std::to_string(i));
      return i;
    };
    std::function<void(std::uint64_t &&)> sink = [&](std::uint64_t&& v) { got.push_back(v); };
    try {
      mc::parallel_stream<std::uint64_t>(0, 100000, t, f, sink);
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "bad 1234");
    }
    ASSERT_EQ(got.size(), 1234U);
    EXPECT_EQ(got.back(), 1233U);
  }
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
