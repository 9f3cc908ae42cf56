#include "src/cli/simulate_cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>

#include "src/core/cli.hpp"
#include "src/core/error.hpp"
#include "tests/cli/run_in_process.hpp"

using namespace ftaudit::sim;
namespace fs = std::filesystem;

namespace {
// Runs `ftaudit simulate ARGS` in-process; returns stdout.
std::string run_cli(std::vector<std::string> args) {
  return ftaudit::testing::run_in_process(register_cli, "simulate", std::move(args));
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ftaudit_sim_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string configs_dir() {
  const char* d = std::getenv("FTAUDIT_SOURCE_DIR");  // set by tests/sim.cmake
  return d ? std::string(d) + "/configs" : "configs";
}
}  // namespace

TEST(SimulateCli, JsonSummaryHasEveryRequiredFieldAndTheParameters) {
  const auto j =
      nlohmann::json::parse(run_cli({"--example", "numerical", "--set", "sim.t_end=2", "--json", "--no-files"}));
  for (const char* k :
       {"events", "ttm_updates", "saving_percent", "min_inter_event_s", "max_abs_e1", "max_abs_e2", "margin_e1",
        "margin_e2", "constraints_ok", "settling_time_e1_s", "observer_settling_s", "max_abs_u", "max_abs_varpi",
        "rhs_evals", "steps", "wall_s", "parameters", "provenance", "status"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["parameters"]["sim.t_end"], 2.0);
  EXPECT_EQ(j["status"], "ok");
}

TEST(SimulateCli, InvalidSetIsRejectedNamingTheField) {
  try {
    run_cli({"--set", "control.v=1.5", "--json", "--no-files"});
    ADD_FAILURE() << "accepted";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_EQ(e.field(), "control.v");
  }
  EXPECT_THROW(run_cli({"--set", "nokey=1", "--no-files"}), ftaudit::InvalidParameter);
  EXPECT_THROW(run_cli({"--set", "control.v", "--no-files"}), ftaudit::InvalidParameter);
  EXPECT_THROW(run_cli({"--example", "pendulum", "--no-files"}), ftaudit::InvalidParameter);
  EXPECT_THROW(run_cli({"--monitor", "weekly", "--no-files"}), ftaudit::InvalidParameter);
}

TEST(SimulateCli, BaselinesRunUnderContinuousMonitoringAndTheTimeTriggeredOnesRefuseAnEventTrigger) {
  // fteso: the proposed trigger with its observer, events located as roots.
  const auto j =
      nlohmann::json::parse(run_cli({"--example", "numerical", "--monitor", "continuous", "--trigger", "aetm", "--set",
                                     "control.design=fteso", "--set", "sim.t_end=1", "--json", "--no-files"}));
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["parameters"]["sim.monitor"], "continuous");
  EXPECT_GT(j["events"].get<long>(), 10);
  // rbfnn and fts under an event trigger: refused before any work, naming trigger.mode, under
  // every monitor.
  for (const char* d : {"control.design=rbfnn", "control.design=fts"})
    for (const char* m : {"continuous", "sampled", "fixed-step"})
      for (const char* t : {"aetm", "fixed"}) {
        try {
          run_cli({"--monitor", m, "--trigger", t, "--set", d, "--json", "--no-files"});
          ADD_FAILURE() << d << " " << m << " " << t << " accepted";
        } catch (const ftaudit::InvalidParameter& e) {
          EXPECT_EQ(e.field(), "trigger.mode") << d << " " << m << " " << t;
        }
      }
  // Time-triggered, they run continuous (an update at every Ts).
  const auto f = nlohmann::json::parse(run_cli({"--monitor", "continuous", "--trigger", "ttm", "--set",
                                                "control.design=fts", "--set", "sim.t_end=1", "--json", "--no-files"}));
  EXPECT_EQ(f["status"], "ok");
  EXPECT_EQ(f["events"], 100);
}

TEST(SimulateCli, ThreadsTwoGivesTheSameSummaryAndOtherCountsAreRejected) {
  const std::vector<std::string> base{"--example", "robot-arm", "--set", "sim.t_end=3", "--json", "--no-files"};
  auto with = [&](const char* n) {
    auto a = base;
    a.insert(a.end(), {"--threads", n});
    auto j = nlohmann::json::parse(run_cli(a));
    EXPECT_EQ(j["threads"], std::atoi(n));
    for (const char* k : {"wall_s", "threads", "provenance"}) j.erase(k);
    return j.dump();
  };
  EXPECT_EQ(with("1"), with("2"));
  for (const char* bad : {"0", "3"}) {
    auto a = base;
    a.insert(a.end(), {"--threads", bad});
    try {
      run_cli(a);
      ADD_FAILURE() << "accepted --threads " << bad;
    } catch (const ftaudit::InvalidParameter& e) {
      EXPECT_EQ(e.field(), "--threads");
      EXPECT_EQ(e.value(), bad);
      EXPECT_EQ(e.allowed(), "1 or 2");
    }
  }
}

TEST(SimulateCli, OneThreadLoopsRefuseTwoThreadsBeforeAnyFileIsWritten) {
  const fs::path d = temp_dir("threads_order_n");
  for (const std::vector<std::string>& ex :
       {std::vector<std::string>{"--example", "motor-arm"}, std::vector<std::string>{"--example", "chain"},
        std::vector<std::string>{"--example", "numerical", "--set", "control.design=fts", "--trigger", "ttm"},
        std::vector<std::string>{"--monitor", "fixed-step"}}) {
    const fs::path out = d / ex[1];
    auto a = ex;
    a.insert(a.end(), {"--threads", "2", "--json", "--out", out.string()});
    try {
      run_cli(a);
      ADD_FAILURE() << "accepted --threads 2 for " << ex[1];
    } catch (const ftaudit::InvalidParameter& e) {
      EXPECT_EQ(e.field(), "--threads");
      EXPECT_EQ(e.value(), "2");
      EXPECT_EQ(e.allowed().rfind("1 (", 0), 0u) << e.allowed();
    }
    EXPECT_FALSE(fs::exists(out)) << ex[1];
  }
  fs::remove_all(d);
}

TEST(SimulateCli, AnOrderNRunListsItsDeparturesFromThePaper) {
  const std::vector<std::string> base = {
      "--example", "chain",        "--set", "plant.n=3",      "--set",  "init.x2=-4.31228524746027",
      "--set",     "sim.Ts=0.001", "--set", "sim.t_end=0.05", "--json", "--no-files"};
  const auto paper = nlohmann::json::parse(run_cli(base));
  EXPECT_TRUE(paper["departures"].is_array());
  EXPECT_TRUE(paper["departures"].empty());
  auto a = base;
  a.insert(a.end(), {"--set", "control.sig_eps=0.01"});
  const auto reg = nlohmann::json::parse(run_cli(a));
  ASSERT_EQ(reg["departures"].size(), 1u);
  EXPECT_EQ(reg["departures"][0].get<std::string>().rfind("control.sig_eps = 0.01: ", 0), 0u);
  EXPECT_EQ(reg["parameters"]["control.sig_eps"], 0.01);
}

TEST(SimulateCli, WritesTrajectoryEventsScenarioAndSummaryFiles) {
  const fs::path d = temp_dir("out");
  run_cli({"--example", "robot-arm", "--set", "sim.t_end=1", "--out", d.string()});
  for (const char* f : {"trajectory.csv", "events.csv", "scenario.toml", "summary.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  std::ifstream tr(d / "trajectory.csv");
  std::string header;
  std::getline(tr, header);
  EXPECT_EQ(header, "t,x1,x2,x_d,e1,e2,d,d_hat,u,varpi,V");
  // the written scenario reproduces the run
  SimulateRequest rq;
  rq.config = (d / "scenario.toml").string();
  const Scenario back = build_scenario(rq);
  EXPECT_EQ(back.example, Example::robot_arm);
  EXPECT_EQ(back.sim.t_end, 1.0);
  fs::remove_all(d);
}

TEST(SimulateCli, ReplayAppliesTheSetColumnsOfTheRequestedRow) {
  const fs::path d = temp_dir("replay");
  Scenario base = default_scenario(Example::numerical);
  base.sim.monitor = Monitor::sampled;
  std::ofstream(d / "scenario.toml") << to_toml(base);
  std::ofstream(d / "samples.csv") << "index,seed_note,set:init.x1,set:control.k11\n"
                                   << "0,a,0.10000000000000001,3\n"
                                   << "7,b,-0.25,6.5\n";
  SimulateRequest rq;
  rq.replay = d.string() + ":7";
  const Scenario s = build_scenario(rq);
  EXPECT_EQ(s.init.x1, -0.25);
  EXPECT_EQ(s.control.k11, 6.5);
  EXPECT_EQ(s.sim.monitor, Monitor::sampled);
  rq.replay = d.string() + ":3";
  EXPECT_THROW(build_scenario(rq), ftaudit::InvalidParameter);
  rq.replay = d.string();
  EXPECT_THROW(build_scenario(rq), ftaudit::InvalidParameter);
  const auto j =
      nlohmann::json::parse(run_cli({"--replay", d.string() + ":0", "--set", "sim.t_end=1", "--json", "--no-files"}));
  EXPECT_EQ(j["parameters"]["init.x1"], 0.1);
  fs::remove_all(d);
}

TEST(SimulateCli, ReplayRefusesASamplesFileWithTwoRowsOfTheRequestedIndex) {
  const fs::path d = temp_dir("replay_dup");
  std::ofstream(d / "scenario.toml") << to_toml(default_scenario(Example::numerical));
  std::ofstream(d / "samples.csv") << "index,set:init.x1\n"
                                   << "3,0.1\n"
                                   << "3,0.2\n"
                                   << "4,0.3\n";
  SimulateRequest rq;
  rq.replay = d.string() + ":3";
  try {
    build_scenario(rq);
    ADD_FAILURE() << "two rows of index 3 were accepted";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_NE(e.allowed().find("two rows with index 3"), std::string::npos) << e.allowed();
  }
  rq.replay = d.string() + ":4";  // the twin: a unique index replays
  EXPECT_EQ(build_scenario(rq).init.x1, 0.3);
  fs::remove_all(d);
}

// The row part of --replay without files (the samples_csv fuzz target of tests/fuzz drives it).
TEST(SimulateCli, ReplayRowFromAStreamAppliesTheRowAndRefusesMalformedTables) {
  const Scenario base = default_scenario(Example::numerical);
  std::istringstream ok("index,set:init.x1,status\r\n0,0.5,ok\r\n4,-0.125,ok\r\n");
  EXPECT_EQ(apply_replay_row(ok, "4", base, "mem:4").init.x1, -0.125);
  auto refused = [&](const std::string& csv, const std::string& index) {
    std::istringstream in(csv);
    EXPECT_THROW(apply_replay_row(in, index, base, "mem:" + index), ftaudit::InvalidParameter) << csv;
  };
  refused("", "0");                                                // empty file
  refused("idx,status\n0,ok\n", "0");                              // first column not index
  refused("index,set:init.x1,status\n3,0.5\n", "3");               // wrong number of columns
  refused("index,set:init.x1,status\n3,0.5,ok\n", "2");            // no such row
  refused("index,set:nokey,status\n0,1,ok\n", "0");                // unknown key
  refused("index,set:init.x1,status\n0,nan,ok\n", "0");            // not a finite number
  refused("index,set:init.x1,status\n0,0.5,ok\n0,0.6,ok\n", "0");  // two rows of one index
}

TEST(SimulateCli, ShippedConfigsLoadAndValidate) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(configs_dir())) {
    if (e.path().extension() != ".toml") continue;
    SimulateRequest rq;
    rq.config = e.path().string();
    EXPECT_NO_THROW(build_scenario(rq)) << e.path();
    ++n;
  }
  EXPECT_GE(n, 2);
}
