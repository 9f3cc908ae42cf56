// `ftaudit bounds [--example numerical|robot-arm] [--set key=value]... [--n N] [--json]
//                 [--table] [--simulate] [--n-table]`
// Rigorous enclosures of the settling-time bounds of Lemma 1 (eqs. 3-7),
// Theorem 1 (eqs. 23-25) and Theorem 2 (eqs. 59, 66-68), printed and corrected
// (lemmas/bounds/bounds_report.hpp). `--set key=[lo,hi]` gives interval answers.
#include "lemmas/bounds/bounds_cli.hpp"

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "lemmas/bounds/bound_inputs.hpp"
#include "lemmas/bounds/bounds_report.hpp"
#include "lemmas/bounds/closed_loop.hpp"
#include "lemmas/bounds/errata.hpp"
#include "lemmas/interval/interval.hpp"
#include "src/core/error.hpp"
#include "src/core/provenance.hpp"
#include "src/core/text.hpp"

namespace ftaudit::lemmas {
namespace {

struct BoundsCliOptions {
  std::string example = "both";
  std::vector<std::string> sets;
  bool json = false;
  bool table = false;
  bool simulate = false;
  std::string n;  // order of Theorem 2 as typed ("" = 2)
  bool n_table = false;
};

std::vector<std::pair<std::string, std::string>> split_sets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : sets) {
    auto key_value = split_key_value(s);
    if (!key_value) throw InvalidParameter("--set", s, "key=value or key=[lo,hi]");
    out.push_back(std::move(*key_value));
  }
  return out;
}

void run(const BoundsCliOptions& o) {
  std::vector<sim::Example> examples;
  if (o.example == "both") {
    examples = {sim::Example::numerical, sim::Example::robot_arm};
  } else if (o.example == "numerical" || o.example == "robot-arm" || o.example == "robot_arm") {
    examples = {sim::parse_example(o.example)};
  } else {
    throw InvalidParameter("--example", o.example, "numerical | robot-arm (default: both)");
  }
  const auto sets = split_sets(o.sets);
  // Validate every input for every example before any work.
  std::vector<bounds::BoundInputs> inputs;
  const int n = o.n.empty() ? 2 : bounds::parse_bounds_order("--n", o.n);
  if (o.n_table && !o.n.empty())
    throw InvalidParameter("--n", o.n, "no --n with --n-table (the table spans n = 2..16)");
  if (o.n_table && (o.table || o.simulate)) {
    throw InvalidParameter("--n-table", o.table ? "--table" : "--simulate",
                           "--n-table alone (with --json, --set, --example)");
  }
  if (o.simulate && n != 2)
    throw InvalidParameter("--n", o.n, "2 with --simulate (the reference closed loop is of order 2)");
  for (auto ex : examples) {
    inputs.push_back(bounds::make_inputs(ex, sets));
    inputs.back().n = n;
  }
  // A key none of the examples' bounds (or, with --simulate, closed loops) reads is refused:
  // it would leave every number unchanged.
  const auto what = o.n_table    ? bounds::BoundsOutput::n_table
                    : o.simulate ? bounds::BoundsOutput::closed_loop
                                 : bounds::BoundsOutput::report;
  for (const auto& [key, value] : sets) {
    std::string why;
    for (const auto& in : inputs) {
      why = bounds::why_bounds_unread(in, what, key);
      if (why.empty()) break;
    }
    if (!why.empty())
      throw InvalidParameter(
          key, value, std::string("a key the bounds read") + (inputs.size() > 1 ? "; on both examples " : "; ") + why);
  }
  if (!ia::outward_rounding_self_test()) {
    throw CommandFailed("bounds: outward rounding self-test failed on this platform; no enclosure is reported");
  }
  if (o.n_table) {
    std::vector<nlohmann::json> tables;
    for (const auto& in : inputs) tables.push_back(bounds::n_table(in));
    if (o.json) {
      nlohmann::json j;
      j["command"] = "bounds --n-table";
      j["provenance"] = provenance_json();
      nlohmann::json settings = nlohmann::json::object();
      for (const auto& [k, v] : sets) settings[k] = v;
      j["settings"] = settings;
      j["tables"] = tables;
      // The same rows flat, with ids, for the report's entry(run, id, r=.., n=..) look-ups.
      j["entries"] = nlohmann::json::array();
      for (const auto& t : tables) {
        for (auto row : t.at("rows")) {
          row["id"] = "theorem2_n_table";
          j["entries"].push_back(row);
        }
        for (auto f : t.at("first_unsound")) {
          f["id"] = "theorem2_n_first_unsound";
          f["example"] = t.at("example");
          j["entries"].push_back(f);
        }
      }
      std::cout << j.dump(2) << '\n';
      return;
    }
    for (const auto& t : tables) {
      if (tables.size() > 1) std::cout << "example " << t.at("example").get<std::string>() << "\n\n";
      std::cout << bounds::format_n_table_md(t);
      if (tables.size() > 1) std::cout << '\n';
    }
    return;
  }
  std::vector<nlohmann::json> reports;
  for (const auto& in : inputs) reports.push_back(bounds::bounds_report(in));
  std::vector<nlohmann::json> checks;
  if (o.simulate) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      checks.push_back(bounds::closed_loop_check(inputs[i], reports[i]));
    }
  }
  if (o.table) {
    std::cout << bounds::format_tradeoff_tsv(reports);
    return;
  }
  if (o.json) {
    nlohmann::json j;
    j["command"] = "bounds";
    j["provenance"] = provenance_json();
    nlohmann::json settings = nlohmann::json::object();
    for (const auto& [k, v] : sets) settings[k] = v;
    j["settings"] = settings;
    j["n"] = n;
    j["entries"] = nlohmann::json::array();
    j["tradeoff"] = nlohmann::json::array();
    for (const auto& r : reports) {
      for (const auto& e : r.at("entries")) j["entries"].push_back(e);
      for (const auto& e : r.at("tradeoff")) j["tradeoff"].push_back(e);
    }
    j["errata"] = bounds::errata_json();
    if (o.simulate) j["closed_loop"] = checks;
    std::cout << j.dump(2) << '\n';
    return;
  }
  for (const auto& r : reports) std::cout << bounds::format_report(r);
  for (const auto& c : checks) {
    std::cout << "closed loop (" << c.at("example").get<std::string>() << "): " << c.at("verdict").get<std::string>()
              << '\n';
    for (const auto& k : c.at("checks")) {
      std::cout << "  theta=" << k.at("theta").dump() << "  observer "
                << k.at("observer").at("verdict").get<std::string>() << " (t_reach "
                << k.at("observer").at("t_reach_s").dump() << " s vs T1 " << k.at("observer").at("T1_hi_s").dump()
                << " s)  controller " << k.at("controller").at("verdict").get<std::string>() << " (t_reach "
                << k.at("controller").at("t_reach_s").dump() << " s vs T1+T "
                << k.at("controller").at("T_total_hi_s").dump() << " s)\n";
    }
  }
}

}  // namespace

void register_bounds_cli(CLI::App& app) {
  auto opts = std::make_shared<BoundsCliOptions>();
  auto* sub =
      app.add_subcommand("bounds",
                         "Rigorous enclosures of Lemma 1 and Theorems 1-2 (settling times T1, T; residual sets), "
                         "printed and corrected");
  sub->add_option("--example", opts->example, "numerical | robot-arm (default: both)");
  sub->add_option("--set", opts->sets,
                  "key=value or key=[lo,hi] (scenario keys as in `simulate`, plus bounds.young_eps, "
                  "bounds.barrier_frac, lemma1.gamma1|gamma2|alpha|beta|vartheta)");
  sub->add_option("--n", opts->n,
                  "order n of Theorem 2, 2..16 (default 2); steps i >= 3 take control.k{i}1, k{i}2 when set "
                  "(i <= 6), else k21, k22; rho over the last step");
  sub->add_flag("--n-table", opts->n_table,
                "table over n = 2..16, r = 1, 2: printed and corrected gamma2 (eq. 66) and T (eq. 68) "
                "enclosures, and where the printed bound is rigorously unsound (markdown, or JSON with --json)");
  sub->add_flag("--json", opts->json, "JSON output (entries, tradeoff, errata, provenance)");
  sub->add_flag("--table", opts->table, "tab-separated theta trade-off table (corrected forms)");
  sub->add_flag("--simulate", opts->simulate,
                "also run the reference closed loop and compare observed settling with T1, T1+T");
  sub->callback([opts] { run(*opts); });
}

}  // namespace ftaudit::lemmas
