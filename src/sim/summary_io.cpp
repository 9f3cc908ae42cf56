// Summary to JSON, trajectory and events to CSV (src/sim/summary.hpp).
#include <cstdio>

#include "src/core/error.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

std::string to_string(RunStatus s) {
  switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::solver_failure: return "solver_failure";
    case RunStatus::non_finite: return "non_finite";
    case RunStatus::zeno_guard: return "zeno_guard";
  }
  return "?";
}

namespace {
nlohmann::json opt_json(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const Summary& S) {
  nlohmann::json j;
  j["status"] = to_string(S.status);
  j["message"] = S.message;
  if (S.status != RunStatus::ok) {
    j["fail_t"] = S.fail_t;
    j["fail_state"] = S.fail_state;
    j["cvode_code"] = S.cvode_code;
    j["cvode_code_name"] = S.cvode_code_name;
  }
  j["t_final"] = S.t_final;
  j["events"] = S.events;
  j["ttm_updates"] = S.ttm_updates;
  j["saving_percent"] = S.saving_percent;
  j["min_inter_event_s"] = opt_json(S.min_inter_event_s);
  j["inter_event_p5_s"] = opt_json(S.inter_event_p5_s);
  j["inter_event_p50_s"] = opt_json(S.inter_event_p50_s);
  j["inter_event_p95_s"] = opt_json(S.inter_event_p95_s);
  j["max_abs_e1"] = S.max_abs_e1;
  j["max_abs_e2"] = S.max_abs_e2;
  j["margin_e1"] = S.margin_e1;
  j["margin_e2"] = S.margin_e2;
  j["t_margin_e1"] = S.t_margin_e1;
  j["t_margin_e2"] = S.t_margin_e2;
  j["constraints_ok"] = S.constraints_ok;
  j["max_abs_xd"] = S.max_abs_xd;
  j["max_abs_d"] = S.max_abs_d;
  j["settling_time_e1_s"] = opt_json(S.settling_time_e1_s);
  j["band_5pct_s"] = opt_json(S.band_5pct_s);
  j["band_1pct_s"] = opt_json(S.band_1pct_s);
  j["band_05pct_s"] = opt_json(S.band_05pct_s);
  j["observer_settling_s"] = opt_json(S.observer_settling_s);
  j["max_abs_u"] = S.max_abs_u;
  j["max_abs_varpi"] = S.max_abs_varpi;
  j["max_abs_varpi_dot"] = S.max_abs_varpi_dot;
  j["e1_transversal_crossings"] = S.e1_transversal_crossings;
  j["worst_eq57_residual"] = S.worst_eq57_residual;
  j["worst_eq33_residual"] = S.worst_eq33_residual;
  j["worst_eq56_residual"] = S.worst_eq56_residual;
  j["rhs_evals"] = S.rhs_evals;
  j["root_evals"] = S.root_evals;
  j["steps"] = S.steps;
  j["restarts"] = S.restarts;
  j["plant_solver"] = S.plant_solver;
  j["trig_math"] = S.trig_math;
  j["observer_splice_s"] = opt_json(S.observer_splice_s);
  j["wall_s"] = S.wall_s;
  return j;
}

void write_trajectory_csv(const Trajectory& tr, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw CommandFailed("cannot write " + path);
  std::fprintf(f, "t,x1,x2,x_d,e1,e2,d,d_hat,u,varpi,V\n");
  for (std::size_t i = 0; i < tr.t.size(); ++i)
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", tr.t[i], tr.x1[i], tr.x2[i],
                 tr.xd[i], tr.e1[i], tr.e2[i], tr.d[i], tr.dhat[i], tr.u[i], tr.varpi[i], tr.V[i]);
  if (std::fclose(f) != 0) throw CommandFailed("cannot write " + path);
}

void write_events_csv(const std::vector<Event>& ev, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw CommandFailed("cannot write " + path);
  std::fprintf(f, "t_k,u_k,inter_event_s\n");
  for (const auto& e : ev) {
    if (e.inter_event_s) std::fprintf(f, "%.17g,%.17g,%.17g\n", e.t, e.u, *e.inter_event_s);
    else std::fprintf(f, "%.17g,%.17g,\n", e.t, e.u);
  }
  if (std::fclose(f) != 0) throw CommandFailed("cannot write " + path);
}

}  // namespace ftaudit::sim
