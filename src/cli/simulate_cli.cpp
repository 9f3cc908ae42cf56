#include "src/cli/simulate_cli.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "src/core/cli.hpp"
#include "src/core/csv.hpp"
#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"
#include "src/core/provenance.hpp"
#include "src/scenario/enum_tables.hpp"
#include "src/sim/simulate.hpp"
#include "src/sim/simulate_baseline.hpp"
#include "src/sim/simulate_n.hpp"

namespace ftaudit::sim {
namespace {

bool S_ok(const RunResult& r) {
  return r.summary.status == RunStatus::ok;
}

}  // namespace

Scenario apply_replay(const std::string& spec, Scenario base) {
  const std::string allowed = "DIR:INDEX with DIR/scenario.toml and a row INDEX of DIR/samples.csv";
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw InvalidParameter("--replay", spec, allowed);
  const std::filesystem::path dir = spec.substr(0, colon);
  const std::string index = spec.substr(colon + 1);
  for (char c : index)
    if (c < '0' || c > '9') throw InvalidParameter("--replay", spec, allowed + " (INDEX a non-negative integer)");
  verify_manifest(dir.string(), {"scenario.toml", "samples.csv"});  // files changed after the run are refused
  Scenario s = load_scenario_toml(dir / "scenario.toml", std::move(base), "--replay");
  std::ifstream in(dir / "samples.csv");
  if (!in) throw InvalidParameter("--replay", spec, allowed + " (cannot read " + (dir / "samples.csv").string() + ")");
  return apply_replay_row(in, index, std::move(s), spec);
}

Scenario apply_replay_row(std::istream& in, const std::string& index, Scenario s, const std::string& spec) {
  const std::string allowed = "DIR:INDEX with DIR/scenario.toml and a row INDEX of DIR/samples.csv";
  std::string line;
  if (!std::getline(in, line)) throw InvalidParameter("--replay", spec, allowed + " (samples.csv is empty)");
  const auto header = split_csv_line(line);
  if (header.empty() || header[0] != "index")
    throw InvalidParameter("--replay", spec, allowed + " (first column of samples.csv must be 'index')");
  std::vector<std::string> row;
  while (std::getline(in, line)) {
    auto cells = split_csv_line(line);
    if (cells.empty() || cells[0] != index) continue;
    if (!row.empty())  // a sweep writes each index once: two rows are not one sample
      throw InvalidParameter("--replay", spec, allowed + " (samples.csv has two rows with index " + index + ")");
    if (cells.size() != header.size())
      throw InvalidParameter("--replay", spec, allowed + " (row " + index + " has the wrong number of columns)");
    row = std::move(cells);
  }
  if (row.empty()) throw InvalidParameter("--replay", spec, allowed + " (no row with index " + index + ")");
  for (std::size_t i = 1; i < header.size(); ++i)
    if (header[i].rfind("set:", 0) == 0) set_value(s, header[i].substr(4), row[i]);
  return s;
}

Scenario build_scenario(const SimulateRequest& req) {
  Scenario s = default_scenario(parse_example(req.example));
  if (!req.replay.empty()) s = apply_replay(req.replay, s);
  if (!req.config.empty()) s = load_scenario_toml(req.config, s);
  if (!req.monitor.empty()) set_value(s, "sim.monitor", req.monitor);
  if (!req.trigger.empty()) set_value(s, "trigger.mode", req.trigger);
  for (const auto& kv : req.sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw InvalidParameter("--set", kv, "key=value");
    set_value(s, kv.substr(0, eq), kv.substr(eq + 1));
  }
  validate(s);
  check_no_unread_keys(s);
  return s;
}

namespace {

std::string keys_footer() {
  std::ostringstream os;
  os << "\nScenario keys (--set key=value, TOML tables [plant] [barrier] ...), current defaults of the numerical "
        "example:\n";
  // The baselines' own keys are listed with their defaults under their design, the order-n
  // examples' own (control.sig_eps) with the chain's.
  std::map<std::string, std::string> vals;
  for (const Design d : {Design::fixed_time, Design::rbfnn, Design::fts, Design::fteso}) {
    Scenario s = default_scenario(Example::numerical);
    s.control.design = d;
    for (const auto& [k, v] : key_values(s)) vals.emplace(k, v);
  }
  for (const auto& [k, v] : key_values(default_scenario(Example::chain))) vals.emplace(k, v);
  vals["control.design"] = "fixed-time";
  for (const auto& [key, help] : key_help()) os << "  " << key << " = " << vals[key] << "  -- " << help << "\n";
  os << "\nOutputs: OUT/trajectory.csv (t,x1,x2,x_d,e1,e2,d,d_hat,u,varpi,V on the sim.output_dt grid), "
        "OUT/events.csv (t_k,u_k,inter_event_s), OUT/summary.json, OUT/scenario.toml.\n"
        "Exit codes: 0 ok, 1 solver failure / non-finite / Zeno guard (summary still written), 2 invalid input.\n";
  return os.str();
}

struct Options {
  SimulateRequest req;
  std::string out = "out/simulate";
  bool json = false;
  bool no_files = false;
  bool help_keys = false;
  int threads = 1;
  bool force = false;
};

/// The run's files through its output directory: trajectory.csv (written by write_trajectory),
/// events.csv, scenario.toml and summary.json (j, completed with "files"), then the manifest.
template <class WriteTrajectory>
void write_run_files(OutDir& out, const std::string& dir_name, WriteTrajectory write_trajectory,
                     const std::vector<Event>& events, const Scenario& s, nlohmann::json& j, RunStatus status) {
  const std::filesystem::path dir = dir_name;
  const std::string tr = out.temp_for("trajectory.csv");
  write_trajectory(tr);
  out.commit("trajectory.csv", tr);
  const std::string ev = out.temp_for("events.csv");
  write_events_csv(events, ev);
  out.commit("events.csv", ev);
  out.write("scenario.toml", to_toml(s));
  j["files"] = {{"trajectory", (dir / "trajectory.csv").string()},
                {"events", (dir / "events.csv").string()},
                {"scenario", (dir / "scenario.toml").string()},
                {"summary", (dir / "summary.json").string()}};
  out.write("summary.json", j.dump(2) + "\n");
  out.finish(status == RunStatus::ok ? "complete" : "failed", {{"run_status", to_string(status)}});
}

/// The order-n examples (chain, motor-arm): simulate_n, the same files.
void run_order_n(const Options& o, const Scenario& s, OutDir* out) {
  const std::vector<std::string> departures = sim::departures(s);
  const RunResultN r = simulate_n(s, out != nullptr);
  const SummaryN& S = r.summary;
  const bool ok = S.status == RunStatus::ok;
  nlohmann::json j = to_json(S);
  j["command"] = "simulate";
  j["parameters"] = to_json(s);
  j["departures"] = departures;
  j["threads"] = 1;
  j["provenance"] = provenance_json();
  if (out)
    write_run_files(
        *out, o.out, [&](const std::string& path) { write_trajectory_csv(r.trajectory, path); }, r.events, s, j,
        S.status);
  if (o.json) {
    std::cout << j.dump(2) << std::endl;
  } else {
    std::cout << "simulate " << to_string(s.example) << " n=" << S.n << " monitor=" << to_string(s.sim.monitor)
              << " trigger=" << to_string(s.trigger.mode) << ": status " << to_string(S.status) << ", " << S.events
              << " events";
    if (ok)
      std::cout << ", constraints " << (S.constraints_ok ? "hold" : "VIOLATED");
    else
      std::cout << "; the run stopped at t = " << S.fail_t << " s: " << S.message;
    std::cout << ", wall " << S.wall_s << " s\n";
    for (const std::string& d : departures) std::cout << "departure from the paper: " << d << "\n";
  }
  if (!ok) throw SolverFailure(to_string(S.status) + ": " + S.message, S.fail_t, S.fail_state, 0, to_string(S.status));
}

void run(const Options& o) {
  if (o.help_keys) {
    std::cout << keys_footer();
    return;
  }
  if (o.threads != 1 && o.threads != 2) throw InvalidParameter("--threads", std::to_string(o.threads), "1 or 2");
  const Scenario s = build_scenario(o.req);
  if (is_baseline(s.control.design) && o.threads != 1)
    throw InvalidParameter("--threads", std::to_string(o.threads), "1 (the baselines' loop has one thread)");
  if (is_order_n(s.example) && o.threads != 1)
    throw InvalidParameter("--threads", std::to_string(o.threads), "1 (the loop of order n has one thread)");
  if (s.sim.monitor == Monitor::fixed_step && o.threads != 1)
    throw InvalidParameter("--threads", std::to_string(o.threads), "1 (the fixed-step loop has one thread)");
  // The output directory is taken (created, locked, checked) before any work.
  std::optional<OutDir> out;
  if (!o.no_files) {
    OutDirSpec spec;
    spec.kind = "simulate";
    spec.scenario_sha256 = digest_of(to_toml(s));
    spec.describe = "a simulate run";
    spec.force = o.force;
    out.emplace(o.out, spec);
  }
  if (is_order_n(s.example)) {
    run_order_n(o, s, out ? &*out : nullptr);
    return;
  }
  RunOptions ro;
  ro.threads = o.threads;
  ro.record_trajectory = !o.no_files;
  ro.record_events = !o.no_files;
  const RunResult r = is_baseline(s.control.design) ? simulate_baseline(s, !o.no_files).run : simulate(s, ro);
  nlohmann::json j = to_json(r.summary);
  j["command"] = "simulate";
  j["parameters"] = to_json(s);
  j["threads"] = ro.threads;
  j["provenance"] = provenance_json();
  if (out)
    write_run_files(
        *out, o.out, [&](const std::string& path) { write_trajectory_csv(r.trajectory, path); }, r.events, s, j,
        r.summary.status);
  if (o.json) {
    std::cout << j.dump(2) << std::endl;
  } else {
    const Summary& S = r.summary;
    std::cout << "simulate " << to_string(s.example)
              << (is_baseline(s.control.design) ? " design=" + name_of(kDesigns, s.control.design) : "")
              << " monitor=" << to_string(s.sim.monitor) << " trigger=" << to_string(s.trigger.mode) << ": status "
              << to_string(S.status) << ", " << S.events << " events (TTM " << S.ttm_updates;
    if (S_ok(r))  // a run that stopped early has no saving and no verdict on the constraints
      std::cout << ", saving " << S.saving_percent << " %), constraints " << (S.constraints_ok ? "hold" : "VIOLATED");
    else
      std::cout << "; the run stopped at t = " << S.t_final << " s: no saving, constraints undecided)";
    std::cout << ", max|e1| " << S.max_abs_e1 << ", wall " << S.wall_s << " s\n";
    if (!o.no_files) std::cout << "outputs in " << o.out << "\n";
  }
  raise_if_failed(r);
}

}  // namespace

void register_cli(CLI::App& app) {
  auto opts = std::make_shared<Options>();
  auto* sub = app.add_subcommand("simulate", "Run the paper's closed loop (Sec. 4 examples) on SUNDIALS CVODE");
  sub->add_option("--example", opts->req.example, "numerical | robot-arm | chain | motor-arm")->capture_default_str();
  sub->add_option("--monitor", opts->req.monitor,
                  "continuous | sampled | fixed-step (default: sim.monitor = continuous)");
  sub->add_option("--trigger", opts->req.trigger, "aetm | fixed | ttm (default: trigger.mode = aetm)");
  sub->add_option("--scenario,--config", opts->req.config,
                  "TOML scenario file applied over the example's defaults (--config: the same option)");
  sub->add_option("--set", opts->req.sets, "key=value override (repeatable; keys below)")->allow_extra_args(false);
  sub->add_option("--replay", opts->req.replay,
                  "DIR:INDEX: DIR/scenario.toml plus the set:<key> columns of row INDEX of DIR/samples.csv");
  sub->add_option("--out", opts->out, "output directory (locked while the run writes it)")->capture_default_str();
  sub->add_flag("--force", opts->force, "clear --out first when it holds another kind of run or other files");
  sub->add_option("--threads", opts->threads,
                  "1 | 2: with 2, a second thread evaluates the output grid and integrates the literal FTDO "
                  "(the same bits; continuous and sampled monitoring)")
      ->capture_default_str();
  sub->add_flag("--json", opts->json, "print the summary as one JSON object on stdout");
  sub->add_flag("--no-files", opts->no_files, "write no files (summary only)");
  sub->add_flag("--help-keys", opts->help_keys, "print every scenario key with its default and range, then exit");
  sub->footer(keys_footer());
  sub->callback([opts] { run(*opts); });
}

}  // namespace ftaudit::sim
