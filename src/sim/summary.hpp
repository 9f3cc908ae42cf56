#pragma once
// The record of one closed-loop run: its outcome (RunStatus, failure details), the summary
// metrics, the trajectory on the output grid and the control updates.
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "src/core/field_table.hpp"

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
  std::optional<double> settling_time_e1_s;                      // band sim.settle_band * max|x_d|
  std::optional<double> band_5pct_s, band_1pct_s, band_05pct_s;  // enter and stay
  std::optional<double> observer_settling_s;                     // band sim.observer_band * max|d|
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
  long interior_roots = 0;                  // roots found inside a step by sim.event_checks (written when > 0)
  std::string plant_solver;                 // cvode-adams | cvode-bdf | erk | dopri5 | naive | fixed-step
  std::string trig_math;                    // libm | libmvec: what sim.trig really used (libm where AVX2 is missing)
  std::optional<double> observer_splice_s;  // sim.observer_splice: hand-over time, none if never
  double wall_s = 0.0;
};

/// A member of a run record R (Summary, SummaryN) of any of the records' field types.
template <class R>
using RecordMember = std::variant<RunStatus R::*, std::string R::*, double R::*, long R::*, int R::*, bool R::*,
                                  std::optional<double> R::*, std::vector<double> R::*>;

/// One row of a run record's field table: name, unit, meaning (FieldInfo) and the member.
template <class R>
struct RecordField {
  FieldInfo info;
  RecordMember<R> member;
  bool failure_only = false;  ///< written only when status != ok
  bool nonzero_only = false;  ///< a count written only when it is not 0 (an opt-in's)
};

using SummaryField = RecordField<Summary>;

/// The field table of Summary, in the order of the struct: the one description of its JSON
/// (to_json writes exactly these keys; an empty optional is null).
inline constexpr SummaryField kSummaryFields[] = {
    {{"status", "", "outcome of the run: ok | solver_failure | non_finite | zeno_guard", Aggregation::value},
     &Summary::status},
    {{"message", "", "failure message (empty when ok)", Aggregation::value}, &Summary::message},
    {{"fail_t", "s", "time of the failure", Aggregation::value}, &Summary::fail_t, true},
    {{"fail_state", "", "state (x1, x2, ...) at the failure", Aggregation::value}, &Summary::fail_state, true},
    {{"cvode_code", "1", "the solver's return code at the failure", Aggregation::value}, &Summary::cvode_code, true},
    {{"cvode_code_name", "", "the solver's name of that code", Aggregation::value}, &Summary::cvode_code_name, true},
    {{"t_final", "s", "time the run reached", Aggregation::final_value}, &Summary::t_final},
    {{"events", "1", "control updates, including the initial one at t = 0", Aggregation::count}, &Summary::events},
    {{"ttm_updates", "1", "updates of time-triggered control, round(t_end / Ts)", Aggregation::count},
     &Summary::ttm_updates},
    {{"saving_percent", "%", "100 (1 - events / ttm_updates)", Aggregation::derived}, &Summary::saving_percent},
    {{"min_inter_event_s", "s", "smallest inter-event time (null: fewer than two updates)",
      Aggregation::min_over_events},
     &Summary::min_inter_event_s},
    {{"inter_event_p5_s", "s", "5th percentile of the inter-event times", Aggregation::percentile},
     &Summary::inter_event_p5_s},
    {{"inter_event_p50_s", "s", "median inter-event time", Aggregation::percentile}, &Summary::inter_event_p50_s},
    {{"inter_event_p95_s", "s", "95th percentile of the inter-event times", Aggregation::percentile},
     &Summary::inter_event_p95_s},
    {{"max_abs_e1", "1", "max |e1| = max |x1 - x_d|", Aggregation::max_over_grid}, &Summary::max_abs_e1},
    {{"max_abs_e2", "1", "max |e2| = max |x2 - alpha_1|", Aggregation::max_over_grid}, &Summary::max_abs_e2},
    {{"margin_e1", "1", "min distance of e1 to its barrier (> 0: constraint satisfied)", Aggregation::min_over_grid},
     &Summary::margin_e1},
    {{"margin_e2", "1", "min distance of e2 to its barrier (> 0: constraint satisfied)", Aggregation::min_over_grid},
     &Summary::margin_e2},
    {{"t_margin_e1", "s", "where margin_e1 occurs", Aggregation::time_of_min}, &Summary::t_margin_e1},
    {{"t_margin_e2", "s", "where margin_e2 occurs", Aggregation::time_of_min}, &Summary::t_margin_e2},
    {{"constraints_ok", "", "both margins > 0", Aggregation::derived}, &Summary::constraints_ok},
    {{"max_abs_xd", "1", "max |x_d|", Aggregation::max_over_grid}, &Summary::max_abs_xd},
    {{"max_abs_d", "1", "max |d|", Aggregation::max_over_grid}, &Summary::max_abs_d},
    {{"settling_time_e1_s", "s", "|e1| in the band sim.settle_band max|x_d|", Aggregation::enter_and_stay},
     &Summary::settling_time_e1_s},
    {{"band_5pct_s", "s", "|e1| in 5 % of max|x_d|", Aggregation::enter_and_stay}, &Summary::band_5pct_s},
    {{"band_1pct_s", "s", "|e1| in 1 % of max|x_d|", Aggregation::enter_and_stay}, &Summary::band_1pct_s},
    {{"band_05pct_s", "s", "|e1| in 0.5 % of max|x_d|", Aggregation::enter_and_stay}, &Summary::band_05pct_s},
    {{"observer_settling_s", "s", "|d - d_hat| in the band sim.observer_band max|d|", Aggregation::enter_and_stay},
     &Summary::observer_settling_s},
    {{"max_abs_u", "1", "max |u|", Aggregation::max_over_grid}, &Summary::max_abs_u},
    {{"max_abs_varpi", "1", "max |varpi|", Aggregation::max_over_grid}, &Summary::max_abs_varpi},
    {{"max_abs_varpi_dot", "1/s", "max |varpi'| (difference quotients between events)", Aggregation::max_over_grid},
     &Summary::max_abs_varpi_dot},
    {{"e1_transversal_crossings", "1", "transversal zero crossings of e1 (Erratum R8)", Aggregation::count},
     &Summary::e1_transversal_crossings},
    {{"worst_eq57_residual", "1", "max relative residual of eq. 57 where eq. 50 holds (<= 0: held)",
      Aggregation::max_over_grid},
     &Summary::worst_eq57_residual},
    {{"worst_eq33_residual", "1", "max relative |Vdot_1 - eq. 33| (check_consistency only)",
      Aggregation::max_over_grid},
     &Summary::worst_eq33_residual},
    {{"worst_eq56_residual", "1", "max relative |Vdot_2 - eq. 56| (check_consistency only)",
      Aggregation::max_over_grid},
     &Summary::worst_eq56_residual},
    {{"rhs_evals", "1", "right-hand side evaluations", Aggregation::count}, &Summary::rhs_evals},
    {{"root_evals", "1", "root function evaluations", Aggregation::count}, &Summary::root_evals},
    {{"steps", "1", "integrator steps", Aggregation::count}, &Summary::steps},
    {{"restarts", "1", "integrator restarts", Aggregation::count}, &Summary::restarts},
    {{"interior_roots", "1",
      "roots found inside a step by sim.event_checks, which the step-end sign test missed (written when > 0)",
      Aggregation::count},
     &Summary::interior_roots,
     false,
     true},
    {{"plant_solver", "", "cvode-adams | cvode-bdf | erk | dopri5 | naive | fixed-step", Aggregation::value},
     &Summary::plant_solver},
    {{"trig_math", "", "libm | libmvec: what sim.trig used", Aggregation::value}, &Summary::trig_math},
    {{"observer_splice_s", "s", "sim.observer_splice hand-over time (null: never)", Aggregation::value},
     &Summary::observer_splice_s},
    {{"wall_s", "s", "wall-clock time of the run", Aggregation::value}, &Summary::wall_s},
};

/// kSummaryFields as a span.
inline std::span<const SummaryField> summary_fields() {
  return kSummaryFields;
}

struct Trajectory {
  std::vector<double> t, x1, x2, xd, e1, e2, d, dhat, u, varpi, V;
};
struct Event {
  double t, u;
  std::optional<double> inter_event_s;  // none for the first update
};

/// The `--json` object: every field of kSummaryFields (the CLI adds "parameters").
nlohmann::json to_json(const Summary& sum);

void write_trajectory_csv(const Trajectory& tr, const std::string& path);
void write_events_csv(const std::vector<Event>& ev, const std::string& path);

}  // namespace ftaudit::sim
