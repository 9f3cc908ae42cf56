#include "src/sim/compare.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "src/core/error.hpp"
#include "src/scenario/enum_tables.hpp"
#include "src/sim/simulate_baseline.hpp"

namespace ftaudit::sim {
namespace {

constexpr CompareField kCompareFields[] = {
    {{"method", "", "proposed | proposed-ttm | rbfnn | fts | fteso", Aggregation::value}, &CompareRecord::method},
    {{"example", "", "the scenario's example", Aggregation::value}, &CompareRecord::example},
    {{"monitor", "", "continuous | sampled | fixed-step", Aggregation::value}, &CompareRecord::monitor},
    {{"trigger", "", "aetm | fixed | ttm: how u was updated", Aggregation::value}, &CompareRecord::trigger},
    {{"plant_solver", "", "the plant integrator of the run (cvode-adams | cvode-bdf | erk | dopri5 | fixed-step)",
      Aggregation::value},
     &CompareRecord::plant_solver},
    {{"status", "", "outcome of the run", Aggregation::value}, &CompareRecord::status},
    {{"message", "", "failure message (empty when ok)", Aggregation::value}, &CompareRecord::message},
    {{"band_5pct_s", "s", "|e1| in 5 % of max|x_d|", Aggregation::enter_and_stay}, &CompareRecord::band_5pct_s, true},
    {{"band_1pct_s", "s", "|e1| in 1 % of max|x_d|", Aggregation::enter_and_stay}, &CompareRecord::band_1pct_s, true},
    {{"band_05pct_s", "s", "|e1| in 0.5 % of max|x_d|", Aggregation::enter_and_stay},
     &CompareRecord::band_05pct_s,
     true},
    {{"iae_e1", "s", "integral of |e1| dt (trapezoids on the grid)", Aggregation::derived},
     &CompareRecord::iae_e1,
     true},
    {{"itae_e1", "s^2", "integral of t |e1| dt", Aggregation::derived}, &CompareRecord::itae_e1, true},
    {{"rms_e1_5_20s", "1", "RMS of e1 over [5, 20] s (to t_end if shorter; null if t_end <= 5)", Aggregation::derived},
     &CompareRecord::rms_e1_5_20s,
     true},
    {{"max_abs_e1_after_1s", "1", "max |e1| over t >= 1 s", Aggregation::max_over_grid},
     &CompareRecord::max_abs_e1_after_1s,
     true},
    {{"max_abs_e2", "1", "max |e2| (the design's own e2)", Aggregation::max_over_grid},
     &CompareRecord::max_abs_e2,
     true},
    {{"margin_e1", "1", "min distance of e1 to its barrier", Aggregation::min_over_grid}, &CompareRecord::margin_e1},
    {{"margin_e2", "1", "min distance of e2 to its barrier", Aggregation::min_over_grid}, &CompareRecord::margin_e2},
    {{"max_abs_u", "1", "max |u|", Aggregation::max_over_events}, &CompareRecord::max_abs_u},
    {{"int_u2", "s", "integral of u^2 dt (u held between updates)", Aggregation::derived}, &CompareRecord::int_u2},
    {{"tv_u", "1", "total variation of u: sum |u_k - u_{k-1}|", Aggregation::derived}, &CompareRecord::tv_u},
    {{"updates", "1", "control updates (events, or samples when time-triggered)", Aggregation::count},
     &CompareRecord::updates},
    {{"max_abs_dtilde_after_1s", "1", "max |d - d_hat| over t >= 1 s (null: no estimate)", Aggregation::max_over_grid},
     &CompareRecord::max_abs_dtilde_after_1s},
    {{"observer_settling_s", "s", "|d - d_hat| in sim.observer_band max|d| (null: no estimate)",
      Aggregation::enter_and_stay},
     &CompareRecord::observer_settling_s},
};

nlohmann::json field_json(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}
nlohmann::json field_json(const RunStatus& x) {
  return to_string(x);
}
template <class T>
nlohmann::json field_json(const T& x) {
  return x;
}

}  // namespace

std::span<const CompareField> compare_fields() {
  return kCompareFields;
}

nlohmann::json to_json(const CompareRecord& r) {
  nlohmann::json j;
  for (const auto& f : kCompareFields) std::visit([&](auto m) { j[f.info.name] = field_json(r.*m); }, f.member);
  return j;
}

bool is_compare_method(const std::string& m) {
  return m == "proposed" || m == "proposed-ttm" || m == "rbfnn" || m == "fts" || m == "fteso";
}

CompareRecord compare_record(const std::string& method, const Scenario& s, const RunResult& r) {
  CompareRecord c;
  const Summary& S = r.summary;
  const Trajectory& T = r.trajectory;
  c.method = method;
  c.example = to_string(s.example);
  c.monitor = to_string(s.sim.monitor);
  c.trigger = is_baseline(s.control.design) && s.control.design != Design::fteso ? "ttm" : to_string(s.trigger.mode);
  c.plant_solver = S.plant_solver;
  c.status = S.status;
  c.message = S.message;
  c.band_5pct_s = S.band_5pct_s;
  c.band_1pct_s = S.band_1pct_s;
  c.band_05pct_s = S.band_05pct_s;
  c.max_abs_e2 = S.max_abs_e2;
  c.margin_e1 = S.margin_e1;
  c.margin_e2 = S.margin_e2;
  c.observer_settling_s = S.observer_settling_s;
  const bool estimate = !is_baseline(s.control.design) || s.control.design == Design::fteso;
  double rms_int = 0.0, rms_t0 = -1.0, rms_t1 = -1.0, dmax = 0.0;
  for (std::size_t k = 0; k < T.t.size(); ++k) {
    const double t = T.t[k], a = std::fabs(T.e1[k]);
    if (t >= 1.0) c.max_abs_e1_after_1s = std::max(c.max_abs_e1_after_1s, a);
    if (t >= 1.0) dmax = std::max(dmax, std::fabs(T.d[k] - T.dhat[k]));
    if (k == 0) continue;
    const double t0 = T.t[k - 1], h = t - t0, b = std::fabs(T.e1[k - 1]);
    c.iae_e1 += 0.5 * h * (a + b);
    c.itae_e1 += 0.5 * h * (t * a + t0 * b);
    if (t0 >= 5.0 - 1e-9 && t <= 20.0 + 1e-9) {
      rms_int += 0.5 * h * (T.e1[k] * T.e1[k] + T.e1[k - 1] * T.e1[k - 1]);
      if (rms_t0 < 0.0) rms_t0 = t0;
      rms_t1 = t;
    }
  }
  if (rms_t1 > rms_t0 && rms_t0 >= 0.0) c.rms_e1_5_20s = std::sqrt(rms_int / (rms_t1 - rms_t0));
  if (estimate) c.max_abs_dtilde_after_1s = dmax;
  if (!estimate) c.observer_settling_s.reset();
  const auto& ev = r.events;
  const double t_end = T.t.empty() ? 0.0 : T.t.back();
  c.updates = static_cast<long>(ev.size());
  for (std::size_t k = 0; k < ev.size(); ++k) {
    const double until = k + 1 < ev.size() ? ev[k + 1].t : t_end;
    c.int_u2 += ev[k].u * ev[k].u * std::max(0.0, until - ev[k].t);
    c.max_abs_u = std::max(c.max_abs_u, std::fabs(ev[k].u));
    if (k > 0) c.tv_u += std::fabs(ev[k].u - ev[k - 1].u);
  }
  return c;
}

Scenario documented_scenario(const std::string& method, Example ex, Monitor m) {
  if (!is_compare_method(method)) throw InvalidParameter("--methods", method, kCompareMethods);
  Scenario s = default_scenario(ex);
  s.sim.monitor = m;
  if (method != "proposed" && method != "proposed-ttm") set_value(s, "control.design", method);
  if (method == "rbfnn" || method == "fts" || method == "proposed-ttm") s.trigger.mode = TriggerMode::ttm;
  validate(s);
  return s;
}

std::vector<std::string> replay_argv(const std::string& method, Example ex, Monitor m) {
  const Scenario s = documented_scenario(method, ex, m);
  std::vector<std::string> a = {"ftaudit",   "simulate",   "--example", to_string(ex),
                                "--monitor", to_string(m), "--trigger", to_string(s.trigger.mode)};
  if (is_baseline(s.control.design)) a.insert(a.end(), {"--set", "control.design=" + method});
  a.push_back("--json");
  return a;
}

CompareRun run_documented(const std::string& method, Example ex, Monitor m) {
  const Scenario s = documented_scenario(method, ex, m);
  CompareRun out;
  if (is_baseline(s.control.design)) {
    out.run = simulate_baseline(s, true).run;
  } else {
    RunOptions o;
    o.record_trajectory = true;
    o.record_events = true;
    out.run = simulate(s, o);
  }
  out.record = compare_record(method, s, out.run);
  return out;
}

nlohmann::json compare_pair(const CompareRecord& p, const CompareRecord& b) {
  nlohmann::json j;
  j["baseline"] = b.method;
  j["example"] = b.example;
  long wins = 0, losses = 0;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& f : kCompareFields) {
    if (!f.lower_is_better) continue;
    std::optional<double> vp, vb;
    std::visit(
        [&](auto m) {
          using M = std::decay_t<decltype(p.*m)>;
          if constexpr (std::is_same_v<M, double>) vp = p.*m, vb = b.*m;
          if constexpr (std::is_same_v<M, std::optional<double>>) vp = p.*m, vb = b.*m;
        },
        f.member);
    nlohmann::json e;
    e["proposed"] = field_json(vp);
    e["baseline"] = field_json(vb);
    std::string winner;
    if (vp && vb) {
      e["ratio"] = *vp > 0.0 ? nlohmann::json(*vb / *vp) : nlohmann::json(nullptr);
      winner = *vp < *vb ? "proposed" : (*vb < *vp ? "baseline" : "tie");
    } else {
      e["ratio"] = nullptr;
      winner = vp ? "proposed" : (vb ? "baseline" : "neither");  // a band never entered loses
    }
    e["winner"] = winner;
    wins += winner == "proposed";
    losses += winner == "baseline";
    metrics[f.info.name] = e;
  }
  j["metrics"] = metrics;
  j["proposed_wins"] = wins;
  j["baseline_wins"] = losses;
  j["proposed_wins_every_metric"] = losses == 0 && p.status == RunStatus::ok;
  return j;
}

}  // namespace ftaudit::sim
