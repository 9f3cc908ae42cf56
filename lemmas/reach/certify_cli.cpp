// `ftaudit certify (--example numerical|robot-arm | --replay SWEEP_DIR:INDEX) [--trigger aetm|fixed]
//                  [--t-end T] [--order P] [--substeps M] [--observer-substeps M] [--tube FILE]
//                  [--json]`
// A validated enclosure of the sampled closed loop (lemmas/reach/certify_loop.hpp) from the
// paper's initial state, or from a sweep sample's scenario and initial state (--replay, read by
// the same code as `simulate --replay`): the certified horizon, the decided trigger events, the
// barrier margins' lower bounds, a proved violation, and where certification stops, the sample and
// its cause. Every option is validated before any work (InvalidParameter: exit 2).
#include "lemmas/reach/certify_cli.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lemmas/interval/interval.hpp"
#include "lemmas/reach/certify_loop.hpp"
#include "lemmas/reach/simulation_check.hpp"
#include "src/cli/simulate_cli.hpp"
#include "src/core/error.hpp"
#include "src/core/out_dir.hpp"
#include "src/core/provenance.hpp"
#include "src/core/text.hpp"
#include "src/sim/simulate.hpp"

namespace ftaudit::lemmas {
namespace {

struct CertifyCliOptions {
  std::string example = "numerical", trigger, t_end = "1", order = "12", substeps = "16", observer_substeps = "1000",
              replay, tube, box, box_around, max_depth = "8", max_boxes = "128", boxes_csv;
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

/// x with 6 significant digits (a sampling instant k Ts in words).
std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

/// The simulator's run of the same scenario under sampled monitoring (its own solver settings),
/// its decisions checked against the certified ones (simulation_check.hpp): the first decision
/// the enclosure proves wrong, or null.
nlohmann::json simulation_json(sim::Scenario s, const reach::CertifyResult& r, const std::string& reproduce) {
  s.sim.monitor = sim::Monitor::sampled;
  sim::RunOptions ro;
  ro.record_trajectory = false;
  const sim::RunResult run = sim::simulate(s, ro);
  const reach::DecisionCheck c = reach::check_decisions(r, run.events, s.sim.Ts, run.summary.t_final);
  nlohmann::json j = {{"status", sim::to_string(run.summary.status)},
                      {"events", run.summary.events},
                      {"samples_compared", c.samples_compared},
                      {"agreeing_events", c.agreeing_events},
                      {"reproduce", reproduce}};
  const std::string compared = std::to_string(c.samples_compared) + " certified samples";
  if (c.first_wrong >= 0) {
    const double t = static_cast<double>(c.first_wrong) * s.sim.Ts;
    const char* simulated = c.simulated_fires ? "fires" : "holds";
    const char* certified = c.certified_fires ? "fires" : "holds";
    j["first_wrong_decision"] = {
        {"sample", c.first_wrong}, {"t_s", t}, {"simulated", simulated}, {"certified", certified}};
    j["statement"] = "takes a decision the enclosure proves wrong at sample " + std::to_string(c.first_wrong) +
                     " (t = " + short_number(t) + " s): it " + simulated + " where every certified trajectory " +
                     certified + "; its events from there on are not the loop's";
  } else {
    j["first_wrong_decision"] = nullptr;
    j["statement"] = "takes every certified decision (" + compared + ")";
  }
  return j;
}

/// The replayed scenario (the code of `simulate --replay`), refused where the certified loop does
/// not model it.
sim::Scenario replay_scenario(const std::string& spec) {
  const auto colon = spec.rfind(':');
  const std::string allowed = "SWEEP_DIR:INDEX with SWEEP_DIR/scenario.toml and a row INDEX of SWEEP_DIR/samples.csv";
  if (colon != std::string::npos && colon > 0 && !std::filesystem::is_directory(spec.substr(0, colon)))
    throw InvalidParameter("--replay", spec, allowed + " (" + spec.substr(0, colon) + " is not a directory)");
  sim::Scenario s = sim::apply_replay(spec, sim::default_scenario(sim::Example::numerical));  // the sweep's example
  sim::validate(s);
  const std::string why = reach::uncertifiable_key(s, true);
  if (!why.empty()) {
    throw InvalidParameter("--replay", spec,
                           "a sweep of the numerical or robot-arm example under sampled monitoring, aetm or fixed "
                           "thresholds, the default reference and design, no sign flips and the literal FTDO (this "
                           "scenario has " +
                               why + ")");
  }
  return s;
}

void write_tube(const std::string& file, const reach::CertifyResult& r, const sim::Scenario& s) {
  std::ofstream out(file);
  if (!out) throw CommandFailed("certify: cannot write --tube " + file);
  out << "sample,t_s,e1_lo,e1_hi,e2_lo,e2_hi,e1_period_lo,e1_period_hi,e2_period_lo,e2_period_hi,x1_lo,x1_hi,x2_lo,"
         "x2_hi,u_lo,u_hi,dtilde_lo,dtilde_hi,ka1,kb1,ka2,kb2\n";
  auto iv = [&out](const ia::Interval& x) {
    out << ',' << format_lossless(x.lower()) << ',' << format_lossless(x.upper());
  };
  for (const auto& b : r.tube) {
    out << b.sample << ',' << format_lossless(static_cast<double>(b.sample) * s.sim.Ts);
    iv(b.e1);
    iv(b.e2);
    iv(b.e1_period);
    iv(b.e2_period);
    iv(b.x1);
    iv(b.x2);
    iv(b.u);
    iv(b.dtilde);
    out << ',' << format_lossless(s.barrier.ka1) << ',' << format_lossless(s.barrier.kb1) << ','
        << format_lossless(s.barrier.ka2) << ',' << format_lossless(s.barrier.kb2) << '\n';
  }
  if (!out) throw CommandFailed("certify: cannot write --tube " + file);
}

/// --box e1=a:b,e2=c:d[,dhat=e:f] inside the admissible set (e1 in (-ka1, kb1), e2 in (-ka2, kb2)).
reach::BoxOptions parse_box(const std::string& spec, const sim::Scenario& s) {
  const std::string allowed = "e1=LO:HI,e2=LO:HI[,dhat=LO:HI] with LO <= HI, e1 inside (-ka1, kb1) = (" +
                              format_lossless(-s.barrier.ka1) + ", " + format_lossless(s.barrier.kb1) +
                              "), e2 inside (-ka2, kb2) = (" + format_lossless(-s.barrier.ka2) + ", " +
                              format_lossless(s.barrier.kb2) + ")";
  reach::BoxOptions b;
  b.dhat = ia::Interval(s.init.dhat);
  bool has1 = false, has2 = false;
  std::size_t pos = 0;
  while (pos <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', pos), spec.size());
    const std::string part = spec.substr(pos, comma - pos);
    pos = comma + 1;
    const auto eq = part.find('='), colon = part.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      throw InvalidParameter("--box", spec, allowed);
    const std::string name = part.substr(0, eq);
    double lo = 0.0, hi = 0.0;
    if (!parse_double(part.substr(eq + 1, colon - eq - 1), lo) || !parse_double(part.substr(colon + 1), hi) ||
        !(lo <= hi))
      throw InvalidParameter("--box", spec, allowed);
    if (name == "e1") {
      if (!(lo > -s.barrier.ka1 && hi < s.barrier.kb1)) throw InvalidParameter("--box", spec, allowed);
      b.e1 = ia::Interval(lo, hi);
      has1 = true;
    } else if (name == "e2") {
      if (!(lo > -s.barrier.ka2 && hi < s.barrier.kb2)) throw InvalidParameter("--box", spec, allowed);
      b.e2 = ia::Interval(lo, hi);
      has2 = true;
    } else if (name == "dhat") {
      b.dhat = ia::Interval(lo, hi);
    } else {
      throw InvalidParameter("--box", spec, allowed);
    }
  }
  if (!has1 || !has2) throw InvalidParameter("--box", spec, allowed);
  return b;
}

const char* outcome_name(reach::BoxOutcome o) {
  return o == reach::BoxOutcome::safe ? "safe" : (o == reach::BoxOutcome::violating ? "violating" : "undecided");
}

/// "ftaudit VERB" and the words naming the scenario (--example EXAMPLE or --replay SPEC), then
/// rest, as one shell command line.
std::string command_line(const CertifyCliOptions& c, const sim::Scenario& s, const char* verb,
                         const std::vector<std::string>& rest) {
  std::vector<std::string> argv = {"ftaudit", verb};
  if (c.replay.empty())
    argv.insert(argv.end(), {"--example", sim::to_string(s.example)});
  else
    argv.insert(argv.end(), {"--replay", c.replay});
  argv.insert(argv.end(), rest.begin(), rest.end());
  return shell_command(argv);
}

void run_box(const CertifyCliOptions& c, const sim::Scenario& s, const reach::CertifyOptions& o, reach::BoxOptions b) {
  const double depth = parse_range("--max-depth", c.max_depth, 0, 24, "an integer in [0, 24]");
  const double boxes = parse_range("--max-boxes", c.max_boxes, 1, 100000, "an integer in [1, 100000]");
  if (depth != std::floor(depth)) throw InvalidParameter("--max-depth", c.max_depth, "an integer in [0, 24]");
  if (boxes != std::floor(boxes)) throw InvalidParameter("--max-boxes", c.max_boxes, "an integer in [1, 100000]");
  b.max_depth = static_cast<int>(depth);
  b.max_boxes = static_cast<long>(boxes);
  if (!c.boxes_csv.empty()) check_output_file("--boxes-csv", c.boxes_csv);
  if (!ia::outward_rounding_self_test()) {
    throw CommandFailed("certify: outward rounding self-test failed on this platform; nothing is certified");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto leaves = reach::certify_boxes(s, o, b);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double area = ia::width(b.e1) * ia::width(b.e2);
  double frac[3] = {0.0, 0.0, 0.0};
  long count[3] = {0, 0, 0};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& l : leaves) {
    const int k = static_cast<int>(l.outcome);
    // a degenerate box (a point or a segment) counts its leaves instead of their area
    frac[k] += area > 0.0 ? ia::width(l.e1) * ia::width(l.e2) / area : 1.0 / static_cast<double>(leaves.size());
    ++count[k];
    list.push_back({{"e1", interval_json(l.e1)},
                    {"e2", interval_json(l.e2)},
                    {"depth", l.depth},
                    {"outcome", outcome_name(l.outcome)},
                    {"certified_horizon_s", l.horizon},
                    {"cause", l.cause},
                    {"detail", l.detail}});
  }
  if (!c.boxes_csv.empty()) {
    std::ofstream out(c.boxes_csv);
    out << "e1_lo,e1_hi,e2_lo,e2_hi,depth,outcome,certified_horizon_s,cause\n";
    for (const auto& l : leaves)
      out << format_lossless(l.e1.lower()) << ',' << format_lossless(l.e1.upper()) << ','
          << format_lossless(l.e2.lower()) << ',' << format_lossless(l.e2.upper()) << ',' << l.depth << ','
          << outcome_name(l.outcome) << ',' << format_lossless(l.horizon) << ',' << l.cause << '\n';
    if (!out) throw CommandFailed("certify: cannot write --boxes-csv " + c.boxes_csv);
  }
  nlohmann::json j;
  j["command"] = "certify";
  j["mode"] = "box";
  std::vector<std::string> rest;
  if (c.box_around.empty())
    rest = {"--box", c.box};
  else
    rest = {"--box-around", c.box_around};
  rest.insert(rest.end(), {"--trigger", sim::to_string(s.trigger.mode), "--t-end", c.t_end, "--order", c.order,
                           "--substeps", c.substeps, "--observer-substeps", c.observer_substeps, "--max-depth",
                           c.max_depth, "--max-boxes", c.max_boxes, "--json"});
  j["reproduce"] = command_line(c, s, "certify", rest);
  j["settings"] = {{"t_end_s", o.t_end},       {"order", o.order},
                   {"substeps", o.substeps},   {"observer_substeps", o.observer_substeps},
                   {"max_depth", b.max_depth}, {"max_boxes", b.max_boxes}};
  j["box"] = {{"e1", interval_json(b.e1)}, {"e2", interval_json(b.e2)}, {"dhat", interval_json(b.dhat)}};
  j["leaves"] = list;
  j["counts"] = {{"safe", count[0]}, {"violating", count[1]}, {"undecided", count[2]}};
  j["volume_fraction"] = {{"safe", frac[0]}, {"violating", frac[1]}, {"undecided", frac[2]}};
  j["elapsed_s"] = secs;
  j["provenance"] = provenance_json();
  if (c.json) {
    std::cout << j.dump(2) << '\n';
    return;
  }
  std::cout << leaves.size() << " boxes: safe " << count[0] << " (" << frac[0] << " of the area), violating "
            << count[1] << " (" << frac[1] << "), undecided " << count[2] << " (" << frac[2] << ")\ntime " << secs
            << " s\n";
}

void run(const CertifyCliOptions& c) {
  reach::CertifyOptions o;
  if (c.example != "numerical" && c.example != "robot-arm")
    throw InvalidParameter("--example", c.example, "numerical | robot-arm");
  sim::Scenario s = sim::default_scenario(sim::parse_example(c.example));
  if (!c.replay.empty()) s = replay_scenario(c.replay);
  if (c.trigger == "aetm")
    s.trigger.mode = sim::TriggerMode::aetm;
  else if (c.trigger == "fixed")
    s.trigger.mode = sim::TriggerMode::fixed;
  else if (!c.trigger.empty())
    throw InvalidParameter("--trigger", c.trigger, "aetm | fixed");
  o.trigger = s.trigger.mode;
  const std::string trigger = sim::to_string(s.trigger.mode);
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
  if (!c.box_around.empty()) {
    if (!c.box.empty()) throw InvalidParameter("--box-around", c.box_around, "either --box or --box-around");
    const double hw = parse_range("--box-around", c.box_around, 0.0, 0.01, "a half-width in [0, 0.01]");
    const auto e = reach::initial_errors(s);
    reach::BoxOptions b;
    const double c1 = ia::median(e[0]), c2 = ia::median(e[1]);
    b.e1 = ia::hull(ia::Interval(c1 - hw, c1 + hw), e[0]);  // around the state's own enclosure
    b.e2 = ia::hull(ia::Interval(c2 - hw, c2 + hw), e[1]);
    b.dhat = ia::Interval(s.init.dhat);
    return run_box(c, s, o, b);
  }
  if (!c.box.empty()) {
    if (!c.replay.empty()) throw InvalidParameter("--box", c.box, "a box of the default scenario, not with --replay");
    if (!c.tube.empty()) throw InvalidParameter("--tube", c.tube, "a point run (--example or --replay), not --box");
    return run_box(c, s, o, parse_box(c.box, s));
  }
  if (!c.tube.empty()) check_output_file("--tube", c.tube);
  if (!ia::outward_rounding_self_test()) {
    throw CommandFailed("certify: outward rounding self-test failed on this platform; nothing is certified");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const reach::CertifyResult r = reach::certify_scenario(s, o);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!c.tube.empty()) write_tube(c.tube, r, s);
  nlohmann::json j;
  j["command"] = "certify";
  const std::string example = sim::to_string(s.example);
  j["reproduce"] = command_line(c, s, "certify",
                                {"--trigger", trigger, "--t-end", c.t_end, "--order", c.order, "--substeps", c.substeps,
                                 "--observer-substeps", c.observer_substeps, "--json"});
  j["settings"] = {{"example", example},      {"trigger", trigger},     {"t_end_s", o.t_end},
                   {"order", o.order},        {"substeps", o.substeps}, {"observer_substeps", o.observer_substeps},
                   {"max_width", o.max_width}};
  if (!c.replay.empty()) {
    j["replay"] = {{"spec", c.replay},
                   {"initial_state", {{"x1", s.init.x1}, {"x2", s.init.x2}, {"dhat", s.init.dhat}}},
                   {"simulate", command_line(c, s, "simulate", {"--monitor", "sampled", "--json"})}};
  }
  // proved_violation: a barrier margin's upper bound < 0 at some instant; proved_safe: every margin
  // positive on [0, t_end] (and every decision decided); else undecided (stop says why)
  j["verdict"] = r.violation_proved ? "proved_violation" : (r.reached_t_end ? "proved_safe" : "undecided");
  if (r.violation_proved) {
    j["violation"] = {{"sample", r.violation.sample},
                      {"t_s", interval_json(r.violation.t)},
                      {"barrier", r.violation.barrier},
                      {"margin", interval_json(r.violation.margin)}};
  } else {
    j["violation"] = nullptr;
  }
  j["decided_until_s"] = r.decided_until;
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
  j["simulation"] =
      simulation_json(s, r, command_line(c, s, "simulate", {"--monitor", "sampled", "--trigger", trigger, "--json"}));
  j["elapsed_s"] = secs;
  j["provenance"] = provenance_json();
  if (c.json) {
    std::cout << j.dump(2) << '\n';
    return;
  }
  std::cout << "certified on [0, " << r.horizon << "] s (" << r.samples << " samples, " << r.events.size()
            << " events), min barrier margins e1 >= " << r.min_margin_e1 << ", e2 >= " << r.min_margin_e2 << '\n';
  if (r.violation_proved)
    std::cout << "proved violation at sample " << r.violation.sample << ": " << r.violation.barrier << " in "
              << ia::to_string(r.violation.margin) << " at t in " << ia::to_string(r.violation.t) << '\n';
  else if (!r.reached_t_end)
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
  sub->add_option("--example", opts->example, "numerical | robot-arm (default numerical)");
  sub->add_option("--replay", opts->replay,
                  "SWEEP_DIR:INDEX: the sweep's scenario and sample INDEX's initial state (as simulate --replay); "
                  "proves a violation, or safety on [0, T], or says why it cannot");
  sub->add_option("--trigger", opts->trigger, "aetm | fixed (default: the scenario's, aetm)");
  sub->add_option("--t-end", opts->t_end, "horizon in seconds, [0.01, 20] (default 1)");
  sub->add_option("--order", opts->order, "Taylor order of the plant integrator, 4..20 (default 12)");
  sub->add_option("--substeps", opts->substeps, "plant steps per sampling period, 1..64 (default 16)");
  sub->add_option("--observer-substeps", opts->observer_substeps,
                  "FTDO comparison steps per sampling period, 1..10000 (default 1000)");
  sub->add_option("--tube", opts->tube,
                  "write the per-sample enclosures (e1, e2 at the sample and over its period, x1, x2, u, d~) "
                  "and the barriers to this CSV");
  sub->add_option("--box", opts->box,
                  "e1=LO:HI,e2=LO:HI[,dhat=LO:HI]: box mode, adaptive bisection of these initial errors into "
                  "boxes certified safe on [0, T], certified violating, or undecided");
  sub->add_option("--box-around", opts->box_around,
                  "HW: box mode on the box of half-width HW (in e1(0), e2(0)) around the paper's initial state "
                  "(with --replay: around the sweep sample's)");
  sub->add_option("--max-depth", opts->max_depth, "box mode: bisections per box, 0..24 (default 8)");
  sub->add_option("--max-boxes", opts->max_boxes, "box mode: certifications in all, 1..100000 (default 128)");
  sub->add_option("--boxes-csv", opts->boxes_csv, "box mode: write the boxes and their outcomes to this CSV");
  sub->add_flag("--json", opts->json, "JSON output");
  sub->callback([opts] { run(*opts); });
}

}  // namespace ftaudit::lemmas
