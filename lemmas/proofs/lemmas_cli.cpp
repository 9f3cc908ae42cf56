// `ftaudit lemmas [--json] [--only ID] [--max-boxes N]`: proves Lemmas 2-5 of
// Zhang et al. (Actuators 2025, 14, 231, Section 2) and refutes their mutated
// twins with the interval branch-and-bound prover (lemmas/proofs/catalogue.hpp).
// Exit 0 iff every entry has its expected status (lemmas proved, twins
// refuted); otherwise the report is still printed and the exit code is 1.
#include "lemmas/proofs/lemmas_cli.hpp"

#include <mpfr.h>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "lemmas/interval/interval.hpp"
#include "lemmas/proofs/catalogue.hpp"
#include "src/core/error.hpp"
#include "src/core/provenance.hpp"

namespace ftaudit::lemmas {
namespace {

struct LemmasOptions {
  bool json = false;
  std::string only;
  long long max_boxes = 2'000'000;
};

void run_lemmas(const LemmasOptions& o) {
  FTAUDIT_THROW_UNLESS(o.max_boxes >= 1 && o.max_boxes <= 1'000'000'000, "--max-boxes", o.max_boxes,
                       "an integer in [1, 1e9]");
  std::vector<proofs::EntrySpec> specs = proofs::catalogue();
  if (!o.only.empty()) {
    std::vector<proofs::EntrySpec> chosen;
    for (proofs::EntrySpec& s : specs) {
      if (s.id == o.only) chosen.push_back(std::move(s));
    }
    if (chosen.empty()) throw InvalidParameter("--only", o.only, proofs::catalogue_ids());
    specs = std::move(chosen);
  }
  if (!ia::outward_rounding_self_test()) {
    throw CommandFailed(
        "lemmas: the outward-rounding self-test failed on this platform; "
        "no interval result can be trusted");
  }
  prover::Options popt;
  popt.max_boxes = static_cast<std::size_t>(o.max_boxes);

  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json entries = nlohmann::json::array();
  bool all_as_expected = true;
  std::ostringstream text;
  char line[256];
  std::snprintf(line, sizeof line, "%-34s %-10s %-10s %10s %9s\n", "id", "status", "expected", "boxes", "time_s");
  text << line;
  for (const proofs::EntrySpec& s : specs) {
    const proofs::EntryResult r = proofs::run_entry(s, popt);
    nlohmann::json j = proofs::to_json(s, r);
    all_as_expected = all_as_expected && r.status == s.expected;
    std::snprintf(line, sizeof line, "%-34s %-10s %-10s %10zu %9.4f\n", s.id.c_str(),
                  prover::to_string(r.status).c_str(), prover::to_string(s.expected).c_str(), r.boxes, r.time_s);
    text << line;
    if (j.contains("sharp_constant")) {
      text << "    sharp constant max x(1 - tanh x) in [" << std::setprecision(17)
           << j["sharp_constant"][0].get<double>() << ", " << j["sharp_constant"][1].get<double>()
           << "]; 0.2785 exceeds it: " << (j["constant_0.2785_exceeds_sharp"].get<bool>() ? "yes" : "no") << "\n";
    }
    for (const auto& p : j["parts"]) {
      if (p.contains("witness")) text << "    witness: " << p["witness"].dump() << "\n";
      if (p["status"] == "undecided") text << "    undecided: " << p["why"].get<std::string>() << "\n";
    }
    entries.push_back(std::move(j));
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.json) {
    nlohmann::json out;
    out["command"] = "lemmas";
    out["outward_rounding_self_test"] = true;
    out["interval_core"] = {{"arithmetic", "Boost.Interval, save_state<rounded_arith_opp<double>>, -frounding-math"},
                            {"transcendentals", "MPFR directed rounding at 53 bits"},
                            {"mpfr", mpfr_get_version()}};
    out["all_as_expected"] = all_as_expected;
    out["total_time_s"] = total;
    out["entries"] = entries;
    out["provenance"] = provenance_json();
    std::cout << out.dump(2) << '\n';
  } else {
    std::cout << text.str() << "total " << total << " s; all as expected: " << (all_as_expected ? "yes" : "no") << '\n';
  }
  if (!all_as_expected) {
    throw CommandFailed("lemmas: some entry does not have its expected status (see report)");
  }
}

}  // namespace

void register_lemmas_cli(CLI::App& app) {
  auto opts = std::make_shared<LemmasOptions>();
  auto* sub =
      app.add_subcommand("lemmas", "Prove Lemmas 2-5 with interval branch and bound; refute their mutated twins");
  sub->add_flag("--json", opts->json, "Write the report as JSON on stdout");
  sub->add_option("--only", opts->only, "Run only the entry with this id (e.g. lemma5)");
  sub->add_option("--max-boxes", opts->max_boxes, "Box budget per proof part (default 2e6)");
  sub->callback([opts] { run_lemmas(*opts); });
}

}  // namespace ftaudit::lemmas
