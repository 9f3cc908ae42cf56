// `ftaudit certify --example numerical [--trigger aetm|fixed] [--t-end T] [--order P]
//                  [--substeps M] [--observer-substeps M] [--json]`
// A validated enclosure of the sampled closed loop from the paper's initial state
// (lemmas/reach/certify_loop.hpp): the certified horizon, the decided trigger events, the
// barrier margins' lower bounds, and where certification stops, the sample and its cause.
// Every option is validated before any work (InvalidParameter: exit 2).
#include "lemmas/reach/certify_cli.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "lemmas/interval/interval.hpp"
#include "lemmas/reach/certify_loop.hpp"
#include "src/core/error.hpp"
#include "src/core/provenance.hpp"
#include "src/core/text.hpp"

namespace ftaudit::lemmas {
namespace {

struct CertifyCliOptions {
  std::string example = "numerical", trigger = "aetm", t_end = "1", order = "12", substeps = "16",
              observer_substeps = "1000";
  bool json = false;
};

double parse_range(const char* field, const std::string& text, double lo, double hi, const char* range) {
  double v = 0.0;
  if (!parse_double(text, v) || !(v >= lo && v <= hi)) throw InvalidParameter(field, text, range);
  return v;
}

nlohmann::json interval_json(const ia::Interval& x) {
  return nlohmann::json::array({x.lower(), x.upper()});
}

void run(const CertifyCliOptions& c) {
  reach::CertifyOptions o;
  if (c.example != "numerical") {
    throw InvalidParameter("--example", c.example, "numerical (robot-arm is not certified yet)");
  }
  if (c.trigger == "aetm")
    o.trigger = sim::TriggerMode::aetm;
  else if (c.trigger == "fixed")
    o.trigger = sim::TriggerMode::fixed;
  else
    throw InvalidParameter("--trigger", c.trigger, "aetm | fixed");
  o.t_end = parse_range("--t-end", c.t_end, 0.01, 20.0, "a number in [0.01, 20] (seconds)");
  const double order = parse_range("--order", c.order, 4, 20, "an integer in [4, 20]");
  const double sub = parse_range("--substeps", c.substeps, 1, 64, "an integer in [1, 64]");
  if (order != std::floor(order)) throw InvalidParameter("--order", c.order, "an integer in [4, 20]");
  if (sub != std::floor(sub)) throw InvalidParameter("--substeps", c.substeps, "an integer in [1, 64]");
  const double osub = parse_range("--observer-substeps", c.observer_substeps, 1, 10000, "an integer in [1, 10000]");
  if (osub != std::floor(osub)) {
    throw InvalidParameter("--observer-substeps", c.observer_substeps, "an integer in [1, 10000]");
  }
  o.observer_substeps = static_cast<int>(osub);
  o.order = static_cast<int>(order);
  o.substeps = static_cast<int>(sub);
  if (!ia::outward_rounding_self_test()) {
    throw CommandFailed("certify: outward rounding self-test failed on this platform; nothing is certified");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const reach::CertifyResult r = reach::certify_numerical(o);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["command"] = "certify";
  j["reproduce"] = "ftaudit certify --example numerical --trigger " + c.trigger + " --t-end " + c.t_end + " --order " +
                   c.order + " --substeps " + c.substeps + " --observer-substeps " + c.observer_substeps + " --json";
  j["settings"] = {{"example", c.example},    {"trigger", c.trigger},   {"t_end_s", o.t_end},
                   {"order", o.order},        {"substeps", o.substeps}, {"observer_substeps", o.observer_substeps},
                   {"max_width", o.max_width}};
  j["certified_horizon_s"] = r.horizon;
  j["reached_t_end"] = r.reached_t_end;
  j["samples_decided"] = r.samples;
  j["events"] = static_cast<long>(r.events.size());
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.events) ev.push_back({{"sample", e.sample}, {"t_s", e.t}, {"u", interval_json(e.u)}});
  j["event_list"] = ev;
  j["min_margin_lower"] = {{"e1", r.min_margin_e1}, {"e2", r.min_margin_e2}};
  j["constraints_proved"] = r.min_margin_e1 > 0.0 && r.min_margin_e2 > 0.0 && r.samples > 0;
  j["at_horizon"] = {
      {"x1", interval_json(r.x1)},           {"x2", interval_json(r.x2)},   {"u", interval_json(r.u)},
      {"d_tilde", interval_json(r.dtilde)},  {"width_x1", ia::width(r.x1)}, {"width_x2", ia::width(r.x2)},
      {"width_d_tilde", ia::width(r.dtilde)}};
  j["max_width_x"] = r.max_width_x;
  if (!r.reached_t_end) {
    j["stop"] = {{"sample", r.stop_sample},
                 {"t_s", r.stop_t},
                 {"cause", r.stop_cause},
                 {"detail", r.stop_detail},
                 {"condition", interval_json(r.stop_condition)}};
  } else {
    j["stop"] = nullptr;
  }
  j["elapsed_s"] = secs;
  j["provenance"] = provenance_json();
  if (c.json) {
    std::cout << j.dump(2) << '\n';
    return;
  }
  std::cout << "certified on [0, " << r.horizon << "] s (" << r.samples << " samples, " << r.events.size()
            << " events), min barrier margins e1 >= " << r.min_margin_e1 << ", e2 >= " << r.min_margin_e2 << '\n';
  if (!r.reached_t_end)
    std::cout << "stopped at sample " << r.stop_sample << ": " << r.stop_cause << " (" << r.stop_detail << ")\n";
  std::cout << "time " << secs << " s\n";
}

}  // namespace

void register_certify_cli(CLI::App& app) {
  auto opts = std::make_shared<CertifyCliOptions>();
  auto* sub = app.add_subcommand(
      "certify",
      "Validated enclosure of the sampled closed loop (interval Taylor + Lohner): certified horizon, "
      "decided trigger events, barrier margins");
  sub->add_option("--example", opts->example, "numerical");
  sub->add_option("--trigger", opts->trigger, "aetm | fixed (default aetm)");
  sub->add_option("--t-end", opts->t_end, "horizon in seconds, [0.01, 20] (default 1)");
  sub->add_option("--order", opts->order, "Taylor order of the plant integrator, 4..20 (default 12)");
  sub->add_option("--substeps", opts->substeps, "plant steps per sampling period, 1..64 (default 16)");
  sub->add_option("--observer-substeps", opts->observer_substeps,
                  "FTDO comparison steps per sampling period, 1..10000 (default 1000)");
  sub->add_flag("--json", opts->json, "JSON output");
  sub->callback([opts] { run(*opts); });
}

}  // namespace ftaudit::lemmas
