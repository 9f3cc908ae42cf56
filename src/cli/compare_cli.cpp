// `ftaudit compare`: the comparison of Section 4.1 (src/sim/compare.hpp, docs/baselines.md).
//   ftaudit compare [--example numerical|robot-arm|both] [--methods proposed,rbfnn,fts,fteso]
//                   [--protocol documented] [--monitor sampled|fixed-step] [--out DIR] [--force] [--json]
// Every argument is checked before any run (exit 2 naming the option, the value as typed and
// what is allowed); then DIR is taken (locked, manifest) and every (method, example) run writes
// DIR/trajectory_<example>_<method>.csv and DIR/events_<example>_<method>.csv; DIR/compare.json
// holds the records, the replay command of each run and each baseline's comparison with the
// proposed method. A run that fails is a record (its status), not an error of the command.
#include "src/cli/compare_cli.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "src/core/cli.hpp"
#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"
#include "src/core/provenance.hpp"
#include "src/core/text.hpp"
#include "src/sim/compare.hpp"

namespace ftaudit::sim {
namespace {

struct CompareOptions {
  std::string example = "both", methods = "proposed,rbfnn,fts,fteso", protocol = "documented";
  std::string monitor = "sampled", out = "out/compare";
  bool force = false, json = false;
};

std::string join(const std::vector<std::string>& a, const char* sep) {
  std::string s;
  for (const auto& x : a) s += (s.empty() ? "" : sep) + x;
  return s;
}

/// Every option checked; the examples and methods in order.
void check(const CompareOptions& o, std::vector<Example>& examples, std::vector<std::string>& methods, Monitor& m) {
  if (o.protocol != "documented")
    throw InvalidParameter("--protocol", o.protocol, "documented (tuned and sweep are not implemented yet)");
  if (o.monitor == "sampled")
    m = Monitor::sampled;
  else if (o.monitor == "fixed-step")
    m = Monitor::fixed_step;
  else
    throw InvalidParameter("--monitor", o.monitor, "sampled | fixed-step (the baselines' loop)");
  if (o.example == "both")
    examples = {Example::numerical, Example::robot_arm};
  else if (o.example == "numerical" || o.example == "robot-arm")
    examples = {parse_example(o.example)};
  else
    throw InvalidParameter("--example", o.example, "numerical | robot-arm | both");
  std::set<std::string> seen;
  std::string rest = o.methods;
  while (true) {
    const auto comma = rest.find(',');
    const std::string m1 = trim(rest.substr(0, comma));
    if (!is_compare_method(m1))
      throw InvalidParameter("--methods", o.methods, std::string("a comma-separated list of ") + kCompareMethods);
    if (!seen.insert(m1).second) throw InvalidParameter("--methods", o.methods, "each method at most once");
    methods.push_back(m1);
    if (comma == std::string::npos) break;
    rest = rest.substr(comma + 1);
  }
  for (const Example ex : examples)
    for (const auto& me : methods) documented_scenario(me, ex, m);  // validates each scenario
}

void run(const CompareOptions& o) {
  std::vector<Example> examples;
  std::vector<std::string> methods;
  Monitor mon = Monitor::sampled;
  check(o, examples, methods, mon);
  OutDirSpec spec;
  spec.kind = "compare";
  spec.describe = "a compare run";
  spec.force = o.force;
  OutDir out(o.out, spec);
  nlohmann::json j;
  j["command"] = "compare";
  j["protocol"] = o.protocol;
  j["monitor"] = to_string(mon);
  j["methods"] = methods;
  nlohmann::json records = nlohmann::json::array(), replay = nlohmann::json::object(), pairs = nlohmann::json::array();
  for (const Example ex : examples) {
    std::vector<CompareRecord> recs;
    for (const auto& me : methods) {
      const CompareRun r = run_documented(me, ex, mon);
      const std::string tag = to_string(ex) + "_" + me;
      const std::string tr = out.temp_for("trajectory_" + tag + ".csv");
      write_trajectory_csv(r.run.trajectory, tr);
      out.commit("trajectory_" + tag + ".csv", tr);
      const std::string ev = out.temp_for("events_" + tag + ".csv");
      write_events_csv(r.run.events, ev);
      out.commit("events_" + tag + ".csv", ev);
      records.push_back(to_json(r.record));
      replay[tag] = join(replay_argv(me, ex, mon), " ");
      recs.push_back(r.record);
      if (!o.json)
        std::cout << "compare " << to_string(ex) << " " << me << ": status " << to_string(r.record.status)
                  << ", iae_e1 " << r.record.iae_e1 << ", max|u| " << r.record.max_abs_u << "\n";
    }
    const auto p =
        std::find_if(recs.begin(), recs.end(), [](const CompareRecord& c) { return c.method == "proposed"; });
    if (p != recs.end())
      for (const auto& b : recs)
        if (b.method != "proposed") pairs.push_back(compare_pair(*p, b));
  }
  j["records"] = records;
  j["replay"] = replay;
  j["comparisons"] = pairs;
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
  sub->add_option("--methods", o->methods, std::string("comma-separated: ") + kCompareMethods)->capture_default_str();
  sub->add_option("--protocol", o->protocol, "documented (every method at its documented defaults)")
      ->capture_default_str();
  sub->add_option("--monitor", o->monitor, "sampled | fixed-step")->capture_default_str();
  sub->add_option("--out", o->out, "output directory (locked while the run writes it)")->capture_default_str();
  sub->add_flag("--force", o->force, "clear --out first when it holds another kind of run or other files");
  sub->add_flag("--json", o->json, "print compare.json on stdout");
  sub->footer(
      "Outputs: OUT/compare.json (records, replay commands, comparisons), OUT/trajectory_<example>_<method>.csv, "
      "OUT/events_<example>_<method>.csv.\nExit codes: 0 done (a failed run is a record), 2 invalid input.\n");
  sub->callback([o] { run(*o); });
}

}  // namespace ftaudit::sim
