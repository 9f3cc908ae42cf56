#pragma once
// The record of one order-n run (src/sim/simulate_n.hpp): its outcome, the summary metrics
// taken at the evaluation points (the sampling instants; continuous monitoring: the grid k Ts and
// the events; per-step vectors index step i at i - 1), the trajectory at
// the sampling instants, and its field table (the one description of its JSON).
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "src/core/field_table.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

struct SummaryN {
  RunStatus status = RunStatus::ok;
  std::string message;
  double fail_t = 0.0;
  std::vector<double> fail_state;  // x_1..x_n, d_hat
  int n = 0;
  double t_final = 0.0;
  long events = 0, ttm_updates = 0;
  double saving_percent = 0.0;
  std::optional<double> min_inter_event_s;
  std::vector<double> max_abs_e, margin_e;  // per error e_1..e_n (margin: min distance to the barrier)
  std::vector<double> max_abs_alpha;        // alpha_1..alpha_{n-1}
  bool constraints_ok = true;
  double max_abs_u = 0.0, max_abs_ubar = 0.0;
  std::optional<double> min_abs_e1_at_sample;  // smallest |e1| at a sampling instant after t = 0
  std::optional<double> min_abs_e1_at_event;   // smallest |e1| at a control update after t = 0
  long e1_sign_changes = 0;                    // between consecutive evaluation points
  std::optional<double> band_5pct_s, band_1pct_s, band_05pct_s, observer_settling_s;
  std::vector<double> worst_step_residual;  // steps 1..n-1: <= 0 where the inequality held
  double worst_eq57_residual = 0.0;         // step n where eq. 50 holds
  long rhs_evals = 0, root_evals = 0;       // of the closed loop (ClosedLoopN)
  long interior_roots = 0;                  // roots found inside a step by sim.event_checks (written when > 0)
  long law_evals = 0;                       // evaluations of the laws (BacksteppingN::eval, Taylor series)
  long steps = 0;
  double wall_s = 0.0;
};

using SummaryNField = RecordField<SummaryN>;  // src/sim/summary.hpp

/// The field table of SummaryN, in the order of its JSON.
inline constexpr SummaryNField kSummaryNFields[] = {
    {{"status", "", "outcome of the run: ok | solver_failure | non_finite | zeno_guard", Aggregation::value},
     &SummaryN::status},
    {{"message", "", "failure message (empty when ok)", Aggregation::value}, &SummaryN::message},
    {{"fail_t", "s", "time of the failure", Aggregation::value}, &SummaryN::fail_t, true},
    {{"fail_state", "", "state (x_1..x_n, d_hat) at the failure", Aggregation::value}, &SummaryN::fail_state, true},
    {{"n", "1", "order of the plant", Aggregation::value}, &SummaryN::n},
    {{"t_final", "s", "last sampling instant reached", Aggregation::final_value}, &SummaryN::t_final},
    {{"events", "1", "control updates, including the initial one at t = 0", Aggregation::count}, &SummaryN::events},
    {{"ttm_updates", "1", "updates of time-triggered control, round(t_end / Ts)", Aggregation::count},
     &SummaryN::ttm_updates},
    {{"saving_percent", "%", "100 (1 - events / ttm_updates)", Aggregation::derived}, &SummaryN::saving_percent},
    {{"min_inter_event_s", "s", "smallest inter-event time (null: fewer than two updates)",
      Aggregation::min_over_events},
     &SummaryN::min_inter_event_s},
    {{"max_abs_e", "1", "max |e_i| per step i = 1..n at the sampling instants", Aggregation::max_over_grid},
     &SummaryN::max_abs_e},
    {{"margin_e", "1",
      "min distance of e_i to its barrier per step, at the sampling instants and at the crossing that stopped a run (> "
      "0: satisfied)",
      Aggregation::min_over_grid},
     &SummaryN::margin_e},
    {{"max_abs_alpha", "1", "max |alpha_i| per virtual law i = 1..n-1", Aggregation::max_over_grid},
     &SummaryN::max_abs_alpha},
    {{"constraints_ok", "", "every e_i inside its barrier at every sample and integrator step", Aggregation::derived},
     &SummaryN::constraints_ok},
    {{"max_abs_u", "1", "max |u|", Aggregation::max_over_events}, &SummaryN::max_abs_u},
    {{"max_abs_ubar", "1", "max |u_bar| at the sampling instants", Aggregation::max_over_grid},
     &SummaryN::max_abs_ubar},
    {{"min_abs_e1_at_sample", "1", "smallest |e1| at a sampling instant after t = 0", Aggregation::min_over_grid},
     &SummaryN::min_abs_e1_at_sample},
    {{"min_abs_e1_at_event", "1", "smallest |e1| at a control update after t = 0", Aggregation::min_over_events},
     &SummaryN::min_abs_e1_at_event},
    {{"e1_sign_changes", "1",
      "sign changes of e1 between consecutive evaluation points (the samples; continuous: the grid and the events)",
      Aggregation::count},
     &SummaryN::e1_sign_changes},
    {{"band_5pct_s", "s", "|e1| in 5 % of max|x_d|", Aggregation::enter_and_stay}, &SummaryN::band_5pct_s},
    {{"band_1pct_s", "s", "|e1| in 1 % of max|x_d|", Aggregation::enter_and_stay}, &SummaryN::band_1pct_s},
    {{"band_05pct_s", "s", "|e1| in 0.5 % of max|x_d|", Aggregation::enter_and_stay}, &SummaryN::band_05pct_s},
    {{"observer_settling_s", "s", "|d - d_hat| in the band sim.observer_band max|d|", Aggregation::enter_and_stay},
     &SummaryN::observer_settling_s},
    {{"worst_step_residual", "1", "max relative residual of the step-i Lyapunov inequality, i = 1..n-1 (<= 0: held)",
      Aggregation::max_over_grid},
     &SummaryN::worst_step_residual},
    {{"worst_eq57_residual", "1", "max relative residual of eq. 57 where eq. 50 holds (<= 0: held)",
      Aggregation::max_over_grid},
     &SummaryN::worst_eq57_residual},
    {{"rhs_evals", "1", "right-hand side evaluations of the closed loop", Aggregation::count}, &SummaryN::rhs_evals},
    {{"root_evals", "1", "root function evaluations (barrier margins, eq. 47's condition)", Aggregation::count},
     &SummaryN::root_evals},
    {{"law_evals", "1",
      "evaluations of the virtual laws and u_bar with their derivatives along the flow (a recorded continuous run "
      "adds up to two per event, for its bracket)",
      Aggregation::count},
     &SummaryN::law_evals},
    {{"interior_roots", "1",
      "roots found inside a step by sim.event_checks, which the step-end sign test missed (written when > 0)",
      Aggregation::count},
     &SummaryN::interior_roots,
     false,
     true},
    {{"steps", "1", "integrator steps (plant and FTDO)", Aggregation::count}, &SummaryN::steps},
    {{"wall_s", "s", "wall-clock time of the run", Aggregation::value}, &SummaryN::wall_s},
};

inline std::span<const SummaryNField> summary_n_fields() {
  return kSummaryNFields;
}

struct TrajectoryN {
  std::vector<double> t, xd, d, dhat, u;
  std::vector<std::vector<double>> x, e;  // [i][k]: x_{i+1}, e_{i+1} at sample k
};

/// The `--json` object of an order-n run: every field of kSummaryNFields.
nlohmann::json to_json(const SummaryN& s);
void write_trajectory_csv(const TrajectoryN& tr, const std::string& path);

}  // namespace ftaudit::sim
