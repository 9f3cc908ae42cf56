#pragma once
// `ftaudit simulate`: builds one Scenario (src/scenario/scenario.hpp) from
//   --example -> --replay DIR:INDEX -> --config FILE -> --monitor/--trigger -> --set key=value (in order),
// runs simulate() (src/sim/simulate.hpp) and writes DIR/trajectory.csv, DIR/events.csv,
// DIR/summary.json, DIR/scenario.toml (lossless); --json prints the summary on stdout.
#include <istream>
#include <string>
#include <vector>

#include "src/scenario/scenario.hpp"

namespace ftaudit::sim {

struct SimulateRequest {
  std::string example = "numerical";
  std::string monitor;            // empty: keep the scenario's
  std::string trigger;            // empty: keep the scenario's
  std::string config;             // TOML file
  std::string replay;             // DIR:INDEX
  std::vector<std::string> sets;  // key=value
};

/// The scenario a request describes (validated). Throws InvalidParameter.
Scenario build_scenario(const SimulateRequest& req);

/// --replay DIR:INDEX: DIR/scenario.toml over `base`, then the `set:<key>` columns of
/// the row of DIR/samples.csv whose `index` column equals INDEX.
Scenario apply_replay(const std::string& spec, Scenario base);

/// The row part of apply_replay, without files: the `set:<key>` columns of the row of
/// `samples` (a samples.csv stream) whose `index` column equals `index`, applied to `s`.
/// `spec` only names the request in messages. Throws InvalidParameter.
Scenario apply_replay_row(std::istream& samples, const std::string& index, Scenario s, const std::string& spec);

}  // namespace ftaudit::sim
