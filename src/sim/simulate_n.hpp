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
#include <vector>

#include "src/scenario/scenario.hpp"
#include "src/sim/summary_n.hpp"

namespace ftaudit::sim {

struct RunResultN {
  SummaryN summary;
  TrajectoryN trajectory;
  std::vector<Event> events;
};

/// Runs an order-n scenario (validate() first). Failures come back as status.
RunResultN simulate_n(const Scenario& s, bool record = true);

}  // namespace ftaudit::sim
