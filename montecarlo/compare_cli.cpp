// `ftaudit compare`: the comparison of Section 4.1 (src/sim/compare.hpp, montecarlo/compare_tuned.hpp,
// montecarlo/compare_sweep.hpp, docs/baselines.md).
//   ftaudit compare [--example numerical|robot-arm|both] [--methods proposed,rbfnn,fts,fteso]
//                   [--protocol documented|tuned|sweep] [--monitor continuous|sampled|fixed-step] [--n N]
//                   [--budget N] [--seed S] [--algorithm A] [--objective iae_e1|band_1pct_s|both]
//                   [--out DIR] [--force] [--json]
// Every argument is checked before any run (exit 2 naming the option, the value as typed and
// what is allowed); then DIR is taken (locked, manifest).
//   documented: every (method, example) run writes DIR/trajectory_<example>_<method>.csv and
//     DIR/events_<example>_<method>.csv; DIR/compare.json holds the records, the replay command
//     of each run, each baseline's comparison with the proposed method, and
//     summary.<example>.<baseline> the verdicts by name;
//   tuned: also each baseline's gains tuned at the proposed method's effort, per objective
//     ("tuned", with every evaluation of the search; summary ... .tuned_<objective>.proposed_wins,
//     .ratio, .evaluated, and .tuned_wins, .settings_disagree against .documented_wins);
//   sweep: also the gains tuned for the first objective over a Sobol sweep of initial states,
//     with win rates and Wilson intervals ("sweep"; summary ... .sweep).
// A run that fails is a record (its status), not an error of the command.
#include "montecarlo/compare_cli.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "montecarlo/compare_sweep.hpp"
#include "montecarlo/compare_tuned.hpp"
#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"
#include "src/core/provenance.hpp"
#include "src/core/text.hpp"
#include "src/sim/compare.hpp"

namespace ftaudit::montecarlo {
namespace {

using sim::CompareRecord;
using sim::Example;
using sim::Monitor;

struct CompareOptions {
  std::string example = "both", methods = "proposed,rbfnn,fts,fteso", protocol = "documented";
  std::string monitor = "sampled", out = "out/compare", objective = "both";
  TuneConfig tune;
  SweepCompareConfig sweep;
  bool force = false, json = false;
};

struct Plan {
  std::vector<Example> examples;
  std::vector<std::string> methods, objectives;
  Monitor monitor = Monitor::sampled;
};

/// Every option checked before any run.
Plan check(const CompareOptions& o) {
  Plan p;
  if (o.protocol != "documented" && o.protocol != "tuned" && o.protocol != "sweep")
    throw InvalidParameter("--protocol", o.protocol, "documented | tuned | sweep");
  if (o.monitor == "continuous")
    p.monitor = Monitor::continuous;
  else if (o.monitor == "sampled")
    p.monitor = Monitor::sampled;
  else if (o.monitor == "fixed-step")
    p.monitor = Monitor::fixed_step;
  else
    throw InvalidParameter("--monitor", o.monitor, "continuous | sampled | fixed-step");
  if (o.example == "both")
    p.examples = {Example::numerical, Example::robot_arm};
  else if (o.example == "numerical" || o.example == "robot-arm")
    p.examples = {sim::parse_example(o.example)};
  else
    throw InvalidParameter("--example", o.example, "numerical | robot-arm | both");
  std::set<std::string> seen;
  std::string rest = o.methods;
  while (true) {
    const auto comma = rest.find(',');
    const std::string m1 = trim(rest.substr(0, comma));
    if (!sim::is_compare_method(m1))
      throw InvalidParameter("--methods", o.methods, std::string("a comma-separated list of ") + sim::kCompareMethods);
    if (!seen.insert(m1).second) throw InvalidParameter("--methods", o.methods, "each method at most once");
    p.methods.push_back(m1);
    if (comma == std::string::npos) break;
    rest = rest.substr(comma + 1);
  }
  for (const Example ex : p.examples)
    for (const auto& me : p.methods) sim::documented_scenario(me, ex, p.monitor);  // validates each scenario
  if (o.protocol != "documented") {
    if (!seen.count("proposed"))
      throw InvalidParameter("--methods", o.methods, "a list with proposed (the tuned protocol's reference)");
    if (o.objective == "both")
      p.objectives = {"iae_e1", "band_1pct_s"};
    else if (o.objective == "iae_e1" || o.objective == "band_1pct_s")
      p.objectives = {o.objective};
    else
      throw InvalidParameter("--objective", o.objective, "iae_e1 | band_1pct_s | both");
    TuneConfig c = o.tune;
    c.objective = p.objectives.front();
    check_tune_config(c);
  }
  if (o.protocol == "sweep") {
    SweepCompareConfig c = o.sweep;
    c.seed = o.tune.seed;
    check_sweep_compare_config(c);
  }
  return p;
}

void run(const CompareOptions& o) {
  const Plan plan = check(o);
  OutDirSpec spec;
  spec.kind = "compare";
  spec.describe = "a compare run";
  spec.force = o.force;
  if (o.protocol != "documented") spec.seed = o.tune.seed;
  OutDir out(o.out, spec);
  nlohmann::json j;
  j["command"] = "compare";
  j["protocol"] = o.protocol;
  j["monitor"] = sim::to_string(plan.monitor);
  j["methods"] = plan.methods;
  nlohmann::json records = nlohmann::json::array(), replay = nlohmann::json::object(), pairs = nlohmann::json::array(),
                 tuned = nlohmann::json::array(), summary = nlohmann::json::object(), sweeps = nlohmann::json::array();
  for (const Example ex : plan.examples) {
    std::vector<CompareRecord> recs;
    for (const auto& me : plan.methods) {
      const sim::CompareRun r = sim::run_documented(me, ex, plan.monitor);
      const std::string tag = sim::to_string(ex) + "_" + me;
      const std::string tr = out.temp_for("trajectory_" + tag + ".csv");
      sim::write_trajectory_csv(r.run.trajectory, tr);
      out.commit("trajectory_" + tag + ".csv", tr);
      const std::string ev = out.temp_for("events_" + tag + ".csv");
      sim::write_events_csv(r.run.events, ev);
      out.commit("events_" + tag + ".csv", ev);
      records.push_back(sim::to_json(r.record));
      replay[tag] = shell_command(sim::replay_argv(me, ex, plan.monitor));
      recs.push_back(r.record);
      if (!o.json)
        std::cout << "compare " << sim::to_string(ex) << " " << me << ": status " << sim::to_string(r.record.status)
                  << ", iae_e1 " << r.record.iae_e1 << ", max|u| " << r.record.max_abs_u << "\n";
    }
    const auto p =
        std::find_if(recs.begin(), recs.end(), [](const CompareRecord& c) { return c.method == "proposed"; });
    if (p == recs.end()) continue;
    // summary.<example>.<baseline>: the verdicts by name (example with '_' for '-').
    std::string exkey = sim::to_string(ex);
    std::replace(exkey.begin(), exkey.end(), '-', '_');
    for (const auto& b : recs) {
      if (b.method == "proposed") continue;
      pairs.push_back(sim::compare_pair(*p, b));
      const auto& c = pairs.back();
      const bool iae = c["metrics"]["iae_e1"]["winner"] == "proposed";
      const bool band = c["metrics"]["band_1pct_s"]["winner"] == "proposed";
      summary[exkey][b.method] = {{"documented_proposed_wins", c["proposed_wins"]},
                                  {"documented_baseline_wins", c["baseline_wins"]},
                                  {"documented_proposed_wins_every_metric", c["proposed_wins_every_metric"]},
                                  {"documented_iae_e1_proposed_wins", iae},
                                  {"documented_band_1pct_s_proposed_wins", band},
                                  {"documented_wins", iae && band}};
    }
    if (o.protocol == "documented") continue;
    // The sweep runs each baseline at the gains tuned for the first objective.
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> sweep_gains;
    for (const auto& me : plan.methods) {
      if (me == "proposed" || me == "proposed-ttm") continue;
      for (const auto& obj : plan.objectives) {
        TuneConfig c = o.tune;
        c.objective = obj;
        const TuneResult t = tune_baseline(me, ex, plan.monitor, *p, c);
        tuned.push_back(to_json(t, *p, ex, plan.monitor));
        summary[exkey][me]["tuned_" + obj] = {{"proposed_wins", tuned.back()["proposed_wins"]},
                                              {"ratio", tuned.back()["ratio"]},
                                              {"feasible", tuned.back()["feasible"]},
                                              {"evaluated", tuned.back()["evaluated_summary"]}};
        // tuned_wins: the proposed method wins every tuned objective; settings_disagree: it wins
        // at the documented defaults but not tuned, or the reverse (the verdict not-reproducible).
        auto& sb = summary[exkey][me];
        sb["tuned_wins"] = (obj == plan.objectives.front() || sb["tuned_wins"].get<bool>()) &&
                           tuned.back()["proposed_wins"].get<bool>();
        sb["settings_disagree"] = sb["documented_wins"].get<bool>() != sb["tuned_wins"].get<bool>();
        if (obj == plan.objectives.front()) sweep_gains.emplace_back(me, t.gains);
        if (!o.json)
          std::cout << "tuned " << sim::to_string(ex) << " " << me << " (" << obj << "): " << tuned.back()["baseline"]
                    << " against " << tuned.back()["proposed"] << (t.feasible ? "" : " (no feasible gains)") << "\n";
      }
    }
    if (o.protocol == "sweep") {
      SweepCompareConfig c = o.sweep;
      c.seed = o.tune.seed;
      sweeps.push_back(sweep_compare(ex, plan.monitor, sweep_gains, c));
      for (const auto& [me, g] : sweep_gains) {
        const auto& r = sweeps.back()["baselines"][me];
        summary[exkey][me]["sweep"] = {{"iae_e1_win_rate", r["iae_e1"]["win_rate"]},
                                       {"band_1pct_s_win_rate", r["band_1pct_s"]["win_rate"]},
                                       {"iae_e1_ci95", r["iae_e1"]["ci95"]}};
      }
    }
  }
  j["records"] = records;
  j["replay"] = replay;
  j["comparisons"] = pairs;
  j["summary"] = summary;
  if (o.protocol == "sweep") j["sweep"] = sweeps;
  if (o.protocol != "documented")
    j["tuned"] = {{"budget", o.tune.budget},
                  {"seed", o.tune.seed},
                  {"algorithm", o.tune.algorithm},
                  {"constraints", "max_abs_u and int_u2 at most the proposed method's"},
                  {"results", tuned}};
  j["provenance"] = provenance_json();
  j["files"] = {{"compare", (std::filesystem::path(o.out) / "compare.json").string()}};
  out.write("compare.json", j.dump(2) + "\n");
  out.finish("complete");
  if (o.json)
    std::cout << j.dump(2) << std::endl;
  else
    std::cout << "outputs in " << o.out << "\n";
}

}  // namespace

void register_compare_cli(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  auto* sub =
      app.add_subcommand("compare", "Compare the proposed method with the baselines rbfnn, fts, fteso (Sec. 4.1)");
  sub->add_option("--example", o->example, "numerical | robot-arm | both")->capture_default_str();
  sub->add_option("--methods", o->methods, std::string("comma-separated: ") + sim::kCompareMethods)
      ->capture_default_str();
  sub->add_option("--protocol", o->protocol,
                  "documented (every method at its documented defaults) | tuned (also each baseline tuned at the "
                  "proposed method's effort) | sweep (also the tuned gains over initial states)")
      ->capture_default_str();
  sub->add_option("--monitor", o->monitor, "continuous | sampled | fixed-step")->capture_default_str();
  sub->add_option("--budget", o->tune.budget, "tuned: evaluations per baseline and objective, 2..10000")
      ->capture_default_str();
  sub->add_option("--seed", o->tune.seed, "tuned: NLopt's seed (stochastic algorithms)")->capture_default_str();
  sub->add_option("--algorithm", o->tune.algorithm, "tuned: LN_SBPLX | LN_COBYLA | GN_CRS2_LM | GN_ISRES")
      ->capture_default_str();
  sub->add_option("--objective", o->objective, "tuned: iae_e1 | band_1pct_s | both")->capture_default_str();
  sub->add_option("--n", o->sweep.n,
                  "sweep: initial states (Sobol over the admissible set), 1..100000; the baselines at the gains "
                  "tuned for the first objective")
      ->capture_default_str();
  sub->add_option("--out", o->out, "output directory (locked while the run writes it)")->capture_default_str();
  sub->add_flag("--force", o->force, "clear --out first when it holds another kind of run or other files");
  sub->add_flag("--json", o->json, "print compare.json on stdout");
  sub->footer(
      "Outputs: OUT/compare.json (records, replay commands, comparisons, tuned results), "
      "OUT/trajectory_<example>_<method>.csv, OUT/events_<example>_<method>.csv.\nExit codes: 0 done (a failed run "
      "is a record), 2 invalid input.\n");
  sub->callback([o] { run(*o); });
}

}  // namespace ftaudit::montecarlo
