#pragma once
// The closed loop of order n (chain, motor-arm; src/model/order_n_plant.hpp) under sampled
// monitoring, as the paper simulates it (Sec. 4: "a fixed simulation step of 0.01 s"):
//   at t_k = k Ts:  the laws alpha_1..alpha_{n-1}, u_bar (src/control/backstepping_n.hpp) at
//                   (t_k, x(t_k), d_hat(t_k)), varpi (eq. 47) with the thresholds of eqs. 48-49
//                   on e_n, and an update u = varpi when |varpi - u| >= rho |u| + h (or every
//                   sample under ttm, and at t = 0);
//   between:        x_i' = f_i + g_i x_{i+1}, x_n' = f_n + g_n u + d with u held, integrated by
//                   Boost.Odeint's Dormand-Prince 5(4) (monitor sampled) or one classical RK4 step
//                   (monitor fixed-step); the literal FTDO (eq. 18) on its own (ObserverTrack,
//                   as for n = 2: it does not depend on the plant or on u).
// The barriers are checked at every accepted integrator step and at every sample; the step-i
// Lyapunov inequalities (steps 1..n-1) at every sample, eq. 57 at the samples where eq. 50 holds.
// Metrics are taken at the sampling instants.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/scenario/scenario.hpp"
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
  long e1_sign_changes = 0;                    // between consecutive sampling instants
  std::optional<double> band_5pct_s, band_1pct_s, band_05pct_s, observer_settling_s;
  std::vector<double> worst_step_residual;  // steps 1..n-1: <= 0 where the inequality held
  double worst_eq57_residual = 0.0;         // step n where eq. 50 holds
  long steps = 0;
  double wall_s = 0.0;
};

struct TrajectoryN {
  std::vector<double> t, xd, d, dhat, u;
  std::vector<std::vector<double>> x, e;  // [i][k]: x_{i+1}, e_{i+1} at sample k
};

struct RunResultN {
  SummaryN summary;
  TrajectoryN trajectory;
  std::vector<Event> events;
};

/// Runs an order-n scenario (validate() first). Failures come back as status.
RunResultN simulate_n(const Scenario& s, bool record = true);

nlohmann::json to_json(const SummaryN& s);
void write_trajectory_csv(const TrajectoryN& tr, const std::string& path);

}  // namespace ftaudit::sim
