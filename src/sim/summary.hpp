#pragma once
// The record of one closed-loop run: its outcome (RunStatus, failure details), the summary
// metrics, the trajectory on the output grid and the control updates.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ftaudit::sim {

enum class RunStatus { ok, solver_failure, non_finite, zeno_guard };
std::string to_string(RunStatus);

struct Summary {
  RunStatus status = RunStatus::ok;
  std::string message;
  // Failure details (status != ok): time, state and named CVODE code.
  double fail_t = 0.0;
  std::vector<double> fail_state;
  int cvode_code = 0;
  std::string cvode_code_name;

  double t_final = 0.0;
  long events = 0;       // control updates, including the initial one at t = 0
  long ttm_updates = 0;  // round(t_end / Ts)
  double saving_percent = 0.0;
  std::optional<double> min_inter_event_s, inter_event_p5_s, inter_event_p50_s, inter_event_p95_s;
  double max_abs_e1 = 0.0, max_abs_e2 = 0.0;
  double margin_e1 = 0.0, margin_e2 = 0.0;      // min distance to the barrier (> 0: satisfied)
  double t_margin_e1 = 0.0, t_margin_e2 = 0.0;  // where it occurs
  bool constraints_ok = true;
  double max_abs_xd = 0.0, max_abs_d = 0.0;
  std::optional<double> settling_time_e1_s;  // band sim.settle_band * max|x_d|
  std::optional<double> band_5pct_s, band_1pct_s, band_05pct_s;  // enter and stay
  std::optional<double> observer_settling_s;  // band sim.observer_band * max|d|
  double max_abs_u = 0.0, max_abs_varpi = 0.0;
  double max_abs_varpi_dot = 0.0;  // difference-quotient estimate between events
  // Sign changes of e1 between consecutive evaluation points with e1' of one sign, |e1'| >= 1e-6,
  // at both: transversal zero crossings, where alpha_1' ~ |e1|^{r(v-1)} e1' is unbounded for
  // v < 1 (Erratum R8). A structural count: it does not depend on the solver resolving the cusp.
  long e1_transversal_crossings = 0;
  // max over the grid of (V2' - RHS of eq. 57) / max(1, |V2'|, |RHS|) where |e_m| <= rho|u| + h
  // (eq. 50 holds); <= 0 means eq. 57 held everywhere it is claimed.
  double worst_eq57_residual = -HUGE_VAL;
  double worst_eq33_residual = 0.0;  // check_consistency only: |Vdot_1 - eq. 33| (relative)
  double worst_eq56_residual = 0.0;  // check_consistency only: |Vdot_2 - eq. 56| (relative)
  long rhs_evals = 0, root_evals = 0, steps = 0, restarts = 0;
  std::string plant_solver;  // cvode-adams | cvode-bdf | erk | dopri5 | naive | fixed-step
  std::string trig_math;     // libm | libmvec: what sim.trig really used (libm where AVX2 is missing)
  std::optional<double> observer_splice_s;  // sim.observer_splice: hand-over time, none if never
  double wall_s = 0.0;
};

struct Trajectory {
  std::vector<double> t, x1, x2, xd, e1, e2, d, dhat, u, varpi, V;
};
struct Event {
  double t, u;
  std::optional<double> inter_event_s;  // none for the first update
};

/// The `--json` object: every Summary field (the CLI adds "parameters").
nlohmann::json to_json(const Summary& sum);

void write_trajectory_csv(const Trajectory& tr, const std::string& path);
void write_events_csv(const std::vector<Event>& ev, const std::string& path);

}  // namespace ftaudit::sim
