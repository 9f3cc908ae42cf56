// Corrected bounds vs the reference closed loop; see closed_loop.hpp.
#include "lemmas/bounds/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "lemmas/bounds/bounds_report.hpp"

namespace ftaudit::lemmas::bounds {
namespace {

using nlohmann::json;

json opt(const std::optional<double>& x) {
  return x ? json(*x) : json(nullptr);
}

std::string verdict(const std::optional<double>& t_reach, double bound_hi, double horizon) {
  if (t_reach && *t_reach <= bound_hi) return "holds";
  if (bound_hi >= horizon) return "beyond_horizon";
  return "violated";
}

double hi(const json& e) {
  return e.at("enclosure")[1].get<double>();
}

}  // namespace

std::optional<double> reach_time(const std::vector<double>& t, const std::vector<double>& v, double level) {
  if (t.empty() || t.size() != v.size()) return std::nullopt;
  for (std::size_t i = t.size(); i-- > 0;) {
    if (!(v[i] <= level)) {  // NaN counts as outside
      if (i + 1 == t.size()) return std::nullopt;
      return t[i + 1];
    }
  }
  return t.front();
}

json closed_loop_check(const BoundInputs& in, const json& report, const sim::RunResult& run) {
  json out;
  const auto& S = run.summary;
  const auto& tr = run.trajectory;
  out["example"] = sim::to_string(in.scenario.example);
  out["initial_state"] = {{"x1", in.scenario.init.x1}, {"x2", in.scenario.init.x2}, {"dhat", in.scenario.init.dhat}};
  out["run_status"] = sim::to_string(S.status);
  out["run_message"] = S.message;
  out["horizon_s"] = S.t_final;
  out["observer_form"] = in.scenario.observer.form == sim::ObserverForm::literal ? "literal" : "implementable";
  out["evidence"] = "numerical (one CVODE run), not a proof";
  json checks = json::array();
  if (S.status != sim::RunStatus::ok || tr.t.empty()) {
    out["checks"] = checks;
    out["verdict"] = "run_failed";
    return out;
  }
  std::vector<double> dt(tr.t.size());
  for (std::size_t i = 0; i < tr.t.size(); ++i) dt[i] = std::fabs(tr.d[i] - tr.dhat[i]);
  const double max_e2 = S.max_abs_e2;
  const double k2 = std::min(in.scenario.barrier.ka2, in.scenario.barrier.kb2);
  const double frac_hi = param(in, "bounds.barrier_frac").upper();
  bool any_violation = false;
  for (const auto& th : report_thetas()) {
    json c;
    c["theta"] = std::stod(th);
    // observer
    const double T1 = hi(find_entry(report, "theorem1_T1", "corrected", th));
    const double dbar = hi(find_entry(report, "theorem1_error_bound", "corrected", th));
    const auto t_obs = reach_time(tr.t, dt, dbar);
    const double band = in.scenario.sim.observer_band * S.max_abs_d;
    json o = {{"T1_hi_s", T1},
              {"dtilde_bound", dbar},
              {"t_reach_s", opt(t_obs)},
              {"verdict", verdict(t_obs, T1, S.t_final)},
              {"band", band},
              {"band_settling_s", opt(S.observer_settling_s)},
              {"band_verdict", verdict(S.observer_settling_s, T1, S.t_final)},
              {"band_implied_by_theorem", band >= dbar}};
    // controller
    const double T = hi(find_entry(report, "theorem2_T", "corrected", th));
    const double Ttot = hi(find_entry(report, "theorem2_T_total", "corrected", th));
    const double Vs = hi(find_entry(report, "theorem2_Xi", "corrected", th));
    const double e1b = hi(find_entry(report, "theorem2_e1_bound", "corrected", th));
    const auto t_ctl = reach_time(tr.t, tr.V, Vs);
    const double eband = in.scenario.sim.settle_band * S.max_abs_xd;
    json k = {{"T_hi_s", T},
              {"T_total_hi_s", Ttot},
              {"V_star", Vs},
              {"t_reach_s", opt(t_ctl)},
              {"verdict", verdict(t_ctl, Ttot, S.t_final)},
              {"precondition_ok", max_e2 <= frac_hi * k2},
              {"max_abs_e2", max_e2},
              {"e1_bound", e1b},
              {"band", eband},
              {"band_settling_s", opt(S.settling_time_e1_s)},
              {"band_verdict", verdict(S.settling_time_e1_s, Ttot, S.t_final)},
              {"band_implied_by_theorem", eband >= e1b}};
    if (o["verdict"] == "violated" || (k["verdict"] == "violated" && k["precondition_ok"])) {
      any_violation = true;
    }
    c["observer"] = std::move(o);
    c["controller"] = std::move(k);
    checks.push_back(std::move(c));
  }
  out["checks"] = std::move(checks);
  out["verdict"] = any_violation ? "finding: bound violated" : "consistent";
  return out;
}

json closed_loop_check(const BoundInputs& in, const json& report) {
  sim::RunOptions opt;
  opt.record_trajectory = true;
  opt.record_events = false;
  const sim::RunResult run = sim::simulate(in.scenario, opt);
  return closed_loop_check(in, report, run);
}

}  // namespace ftaudit::lemmas::bounds
