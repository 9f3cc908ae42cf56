#pragma once
// What `ftaudit sweep`, `falsify` and `inverse` share (montecarlo/sweep_cli.cpp,
// montecarlo/search_cli.cpp): the options of the scenario and of the sampled space (Common,
// add_common), the scenario they build (base_scenario), the checks of the shared options, the
// output directory's spec and the model's description in every JSON output.
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "montecarlo/checks.hpp"
#include "montecarlo/zeno.hpp"
#include "src/core/cli.hpp"
#include "src/core/out_dir.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::montecarlo::cli {

/// The options of every search over a scenario's sampled space.
struct Common {
  std::string example = "numerical";
  std::string scenario_file;
  std::vector<std::string> sets;
  std::string monitor;  // default: sampled, unless --scenario sets sim.monitor
  std::vector<std::string> ranges;
  double margin = 0.01;
  std::string settle_metric = "band_1pct_s";
  std::string t_bound_text;  // as typed; "" = no bound
  double t_bound = std::nan("");
  double zeno_window = 1e-3;
  std::size_t zeno_max_events = 200;
  std::string out;
  bool force = false;
  bool json = false;
};

/// A whole decimal number in [lo, hi], reported as typed otherwise (no wrapping of -1, no
/// saturation of 99999999999999999999999, no hex).
std::uint64_t parse_count(const std::string& field, const std::string& text, std::uint64_t lo, std::uint64_t hi,
                          const std::string& allowed);
/// An optional time bound: "" = none; otherwise a finite number > 0 (nan, inf, 0, -1 refused).
double parse_bound(const std::string& field, const std::string& text);
void add_common(CLI::App* sub, Common& c);
/// The spec of an output directory: its kind, what identifies the run, and a description.
OutDirSpec out_spec(const std::string& kind, const std::string& defining_text, const std::string& toml,
                    std::optional<std::uint64_t> seed, const std::string& describe, bool force);
/// The example's scenario under the sweep defaults, --scenario, --monitor and --set, validated
/// (c.t_bound parsed on the way).
sim::Scenario base_scenario(Common& c);
void check_settle_metric(const std::string& m);
SummaryOptions summary_options(const sim::Scenario& s, const Common& c, const std::string& dir);
/// The model a search ran (example, monitor, design, metric, bounds, Zeno rule, departures).
nlohmann::json model_json(const sim::Scenario& s, const Common& c);
ZenoOptions zeno_options(const Common& c);
/// Refuses (InvalidParameter: the option's name, its values as typed, `allowed`) the first of
/// `names` given on `sub`'s command line: an option the command would otherwise ignore.
void refuse_given(const CLI::App& sub, std::initializer_list<const char*> names, const std::string& allowed);

}  // namespace ftaudit::montecarlo::cli
