// `ftaudit compare` (montecarlo/compare_cli.cpp): refusals before any work, the documented and the
// tuned protocol.
#include "montecarlo/compare_cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>

#include "src/core/error.hpp"
#include "src/sim/compare.hpp"
#include "tests/cli/run_in_process.hpp"

using namespace ftaudit::sim;
using ftaudit::montecarlo::register_compare_cli;
namespace fs = std::filesystem;

namespace {
std::string run_compare(std::vector<std::string> args) {
  return ftaudit::testing::run_in_process(register_compare_cli, "compare", std::move(args));
}
std::string refused_field(const std::vector<std::string>& args) {
  try {
    run_compare(args);
  } catch (const ftaudit::InvalidParameter& e) {
    return e.field();
  }
  return "";
}
}  // namespace

TEST(CompareCli, RefusesBadInputBeforeAnyWorkNamingTheOption) {
  const fs::path d = fs::temp_directory_path() / ("ftaudit_compare_refused_" + std::to_string(::getpid()));
  fs::remove_all(d);
  EXPECT_EQ(refused_field({"--protocol", "random", "--out", d.string()}), "--protocol");
  EXPECT_EQ(refused_field({"--protocol", "sweep", "--n", "0", "--out", d.string()}), "--n");
  EXPECT_EQ(refused_field({"--protocol", "tuned", "--methods", "fts", "--out", d.string()}), "--methods");
  EXPECT_EQ(refused_field({"--protocol", "tuned", "--budget", "1", "--out", d.string()}), "--budget");
  EXPECT_EQ(refused_field({"--protocol", "tuned", "--objective", "rms", "--out", d.string()}), "--objective");
  EXPECT_EQ(refused_field({"--protocol", "tuned", "--algorithm", "LD_MMA", "--out", d.string()}), "algorithm");
  EXPECT_EQ(refused_field({"--methods", "proposed,nn", "--out", d.string()}), "--methods");
  EXPECT_EQ(refused_field({"--methods", "fts,fts", "--out", d.string()}), "--methods");
  EXPECT_EQ(refused_field({"--example", "chain", "--out", d.string()}), "--example");
  EXPECT_EQ(refused_field({"--monitor", "weekly", "--out", d.string()}), "--monitor");
  EXPECT_FALSE(fs::exists(d));  // refused before the output directory was taken
}

TEST(CompareCli, DocumentedProtocolWritesRecordsReplaysAndComparisons) {
  const fs::path d = fs::temp_directory_path() / ("ftaudit_compare_doc_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto j = nlohmann::json::parse(
      run_compare({"--example", "numerical", "--methods", "proposed,rbfnn,fts,fteso", "--out", d.string(), "--json"}));
  std::ifstream in(d / "compare.json");
  ASSERT_TRUE(in.good());
  EXPECT_EQ(nlohmann::json::parse(in)["records"], j["records"]);
  ASSERT_EQ(j["records"].size(), 4U);
  ASSERT_EQ(j["comparisons"].size(), 3U);
  for (const auto& r : j["records"]) {
    EXPECT_EQ(r["status"], "ok") << r["method"];
    for (const auto& f : compare_fields()) EXPECT_TRUE(r.contains(f.info.name)) << f.info.name;
  }
  EXPECT_EQ(j["replay"]["numerical_rbfnn"],
            "ftaudit simulate --example numerical --monitor sampled --trigger ttm --set control.design=rbfnn --json");
  EXPECT_TRUE(fs::exists(d / "trajectory_numerical_fteso.csv"));
  EXPECT_TRUE(fs::exists(d / "manifest.json"));
  // The record of a method equals the record of its replayed run.
  const CompareRun again = run_documented("fts", Example::numerical, Monitor::sampled);
  EXPECT_EQ(to_json(again.record), j["records"][2]);
  fs::remove_all(d);
}

TEST(CompareCli, DocumentedProtocolUnderContinuousMonitoring) {
  // Every method under continuous monitoring: the proposed design and fteso with events located
  // as roots of the event condition, rbfnn and fts time-triggered; the trigger mode and the
  // monitor are part of each record.
  const fs::path d = fs::temp_directory_path() / ("ftaudit_compare_cont_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto j = nlohmann::json::parse(run_compare({"--example", "numerical", "--methods", "proposed,rbfnn,fts,fteso",
                                                    "--monitor", "continuous", "--out", d.string(), "--json"}));
  EXPECT_EQ(j["monitor"], "continuous");
  ASSERT_EQ(j["records"].size(), 4U);
  for (const auto& r : j["records"]) {
    EXPECT_EQ(r["status"], "ok") << r["method"];
    EXPECT_EQ(r["monitor"], "continuous");
  }
  const auto& p = j["records"][0];
  const auto& fteso = j["records"][3];
  EXPECT_EQ(p["trigger"], "aetm");
  EXPECT_EQ(j["records"][1]["trigger"], "ttm");
  EXPECT_EQ(j["records"][1]["updates"], 2000);
  EXPECT_EQ(fteso["trigger"], "aetm");
  // The same laws and trigger with another observer: about as many events, the same band time.
  EXPECT_LT(std::labs(fteso["updates"].get<long>() - p["updates"].get<long>()), p["updates"].get<long>() / 10);
  EXPECT_NEAR(fteso["band_1pct_s"].get<double>(), p["band_1pct_s"].get<double>(), 0.02);
  EXPECT_EQ(j["replay"]["numerical_fteso"],
            "ftaudit simulate --example numerical --monitor continuous --trigger aetm --set control.design=fteso "
            "--json");
  // The record of a method equals the record of its replayed run.
  EXPECT_EQ(to_json(run_documented("fteso", Example::numerical, Monitor::continuous).record), fteso);
  fs::remove_all(d);
}

TEST(CompareCli, TunedProtocolTunesEachBaselineAtTheProposedEffort) {
  const fs::path d = fs::temp_directory_path() / ("ftaudit_compare_tuned_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto j =
      nlohmann::json::parse(run_compare({"--example", "numerical", "--methods", "proposed,fts", "--protocol", "tuned",
                                         "--monitor", "fixed-step", "--budget", "12", "--out", d.string(), "--json"}));
  const auto& res = j["tuned"]["results"];
  ASSERT_EQ(res.size(), 2U);  // fts x (iae_e1, band_1pct_s)
  const auto& proposed = j["records"][0];
  for (const auto& r : res) {
    EXPECT_EQ(r["method"], "fts");
    EXPECT_LE(r["evaluations"].get<long>(), 12);
    EXPECT_TRUE(r["gains"].contains("control.k11"));
    if (r["feasible"].get<bool>()) {
      EXPECT_LE(r["record"]["max_abs_u"].get<double>(), proposed["max_abs_u"].get<double>());
      EXPECT_LE(r["record"]["int_u2"].get<double>(), proposed["int_u2"].get<double>());
    }
    if (!r["baseline"].is_null()) {
      EXPECT_EQ(r["proposed_wins"].get<bool>(), r["proposed"].get<double>() < r["baseline"].get<double>());
    }
    EXPECT_NE(r["replay"].get<std::string>().find("--set control.k11="), std::string::npos);
    const auto& v = j["summary"]["numerical"]["fts"]["tuned_" + r["objective"].get<std::string>()];
    EXPECT_EQ(v["proposed_wins"], r["proposed_wins"]);
    EXPECT_EQ(v["ratio"], r["ratio"]);
  }
  EXPECT_EQ(j["summary"]["numerical"]["fts"]["documented_proposed_wins"], j["comparisons"][0]["proposed_wins"]);
  // The verdict's inputs: wins at the documented defaults (IAE and 1 % band), wins tuned (both
  // objectives), and whether the two disagree (not-reproducible).
  const auto& sf = j["summary"]["numerical"]["fts"];
  const auto& cm = j["comparisons"][0]["metrics"];
  const bool doc = cm["iae_e1"]["winner"] == "proposed" && cm["band_1pct_s"]["winner"] == "proposed";
  EXPECT_EQ(sf["documented_wins"].get<bool>(), doc);
  const bool tuned = res[0]["proposed_wins"].get<bool>() && res[1]["proposed_wins"].get<bool>();
  EXPECT_EQ(sf["tuned_wins"].get<bool>(), tuned);
  EXPECT_EQ(sf["settings_disagree"].get<bool>(), doc != tuned);
  EXPECT_EQ(sf["tuned_iae_e1"]["evaluated"], res[0]["evaluated_summary"]);
  EXPECT_EQ(res[0]["evaluated"].size(), res[0]["evaluations"].get<std::size_t>());
  fs::remove_all(d);
}

TEST(CompareCli, SweepProtocolCountsWinsOverInitialStatesWithWilsonIntervals) {
  const fs::path d = fs::temp_directory_path() / ("ftaudit_compare_sweep_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const auto j = nlohmann::json::parse(
      run_compare({"--example", "numerical", "--methods", "proposed,fts", "--protocol", "sweep", "--monitor",
                   "fixed-step", "--budget", "4", "--objective", "iae_e1", "--n", "6", "--out", d.string(), "--json"}));
  ASSERT_EQ(j["sweep"].size(), 1U);
  const auto& s = j["sweep"][0];
  EXPECT_EQ(s["n"], 6);
  const auto& fts = s["baselines"]["fts"];
  // The sweep runs the gains the tuned protocol found.
  EXPECT_EQ(fts["gains"], j["tuned"]["results"][0]["gains"]);
  const long accounted = fts["refused_states"].get<long>() + fts["failed_runs"].get<long>() +
                         fts["iae_e1"]["compared"].get<long>() + s["proposed_failed"].get<long>();
  EXPECT_EQ(accounted, 6);
  if (fts["iae_e1"]["compared"].get<long>() > 0) {
    const double rate = fts["iae_e1"]["win_rate"].get<double>();
    EXPECT_LE(fts["iae_e1"]["ci95"][0].get<double>(), rate);
    EXPECT_GE(fts["iae_e1"]["ci95"][1].get<double>(), rate);
  }
  EXPECT_EQ(j["summary"]["numerical"]["fts"]["sweep"]["iae_e1_win_rate"], fts["iae_e1"]["win_rate"]);
  fs::remove_all(d);
}
