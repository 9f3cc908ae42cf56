#pragma once
// The closed loop of order n (chain, motor-arm; src/model/order_n_plant.hpp). Sampled
// monitoring, as the paper simulates it (Sec. 4: "a fixed simulation step of 0.01 s"):
//   at t_k = k Ts:  the laws alpha_1..alpha_{n-1}, u_bar (src/control/backstepping_n.hpp) at
//                   (t_k, x(t_k), d_hat(t_k)), varpi (eq. 47) with the thresholds of eqs. 48-49
//                   on e_n, and an update u = varpi when |varpi - u| >= rho |u| + h (or every
//                   sample under ttm, and at t = 0);
//   between:        x_i' = f_i + g_i x_{i+1}, x_n' = f_n + g_n u + d with u held, integrated by
//                   the plant solver of sim.solver (src/solvers/plant_solver.hpp, as for n = 2)
//                   with the barrier margins of e_1..e_n as root functions (monitor sampled), or
//                   by one step of sim.integrator, RK4 or Euler (monitor fixed-step); the literal FTDO (eq. 18) on
//                   its own (ObserverTrack, as for n = 2: it does not depend on the plant or on
//                   u), or the implementable FTDO integrated with the plant
//                   (src/sim/closed_loop_n.hpp).
// Continuous monitoring: the same plant solver with the event condition as a further root
// function; a root of the condition is an event (u = varpi there, the solver restarts), a root
// of a margin stops the run. Sampled and continuous monitoring run on the event loop of
// src/sim/event_driver.hpp (src/sim/simulate_n_adaptive.cpp); their metrics are taken at the
// output grid (sim.output_dt), the sampling instants and the events.
// The step-i Lyapunov inequalities (steps 1..n-1) are checked at every evaluation point, eq. 57
// at those where eq. 50 holds; fixed-step runs are evaluated at the sampling instants.
#include <functional>
#include <memory>
#include <vector>

#include "src/scenario/scenario.hpp"
#include "src/sim/summary_n.hpp"
#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// The event condition of eq. 47 around a located event t_k (continuous monitoring), under
/// the u held before it: at t_k - kEventBracket_s (from the solver's interpolant of the step
/// that found the root; NaN where that step began after it) and at t_k. Located: before < 0
/// <= at.
struct EventBracket {
  double t = 0.0, before = 0.0, at = 0.0;
};
inline constexpr double kEventBracket_s = 1e-9;

struct RunResultN {
  SummaryN summary;
  TrajectoryN trajectory;
  std::vector<Event> events;
  std::vector<EventBracket> brackets;  // one per located event (recorded runs)
};

/// The parts of a run a mutated twin may replace (tests/sim/).
struct PartsN {
  /// The plant solver of continuous monitoring (empty: make_plant_solver).
  std::function<std::unique_ptr<PlantSolver>(const PlantSolverSettings&, OdeSystem&, SUNContext)> solver;
};

/// Runs an order-n scenario (validate() first). Failures come back as status.
RunResultN simulate_n(const Scenario& s, bool record = true, const PartsN& parts = {});

}  // namespace ftaudit::sim
