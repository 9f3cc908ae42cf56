#pragma once
// The closed loop of a comparison baseline (control.design = rbfnn | fts | fteso,
// docs/baselines.md) for the n = 2 examples:
//   at t_k = k Ts:  the controller (src/sim/baseline_controller.hpp) at (t_k, x, xi): rbfnn and fts
//                   apply u = u_bar (time-triggered), fteso computes varpi (eq. 47) and updates
//                   u = varpi when |varpi - u| >= rho |u| + h (trigger.mode; every sample under ttm)
//                   and at t = 0; under continuous monitoring fteso's event trigger acts where the
//                   condition's root is, between the samples;
//   between:        the true plant x' (eq. 1) under the held u together with the controller's
//                   states xi' (RBF weights and surface filter, or the FTESO), integrated by the
//                   proposed loop's plant solver of sim.solver and sim.lmm (continuous and
//                   sampled: src/sim/simulate_baseline_adaptive.cpp) or one RK4 or Euler step
//                   (fixed-step, sim.integrator).
// The barriers are root functions between the query instants and checked at every one (a run
// that reaches one stops: status non_finite; fixed-step: at the samples). Metrics are taken at
// the query instants and filled into the n = 2 Summary (fields the baselines have no counterpart
// for, the eq. 33/56/57 residuals and varpi', are null); the trajectory has the n = 2 columns
// (varpi = u_bar for time-triggered designs, d_hat = 0 for rbfnn and fts).
#include <functional>
#include <vector>

#include "src/scenario/scenario.hpp"
#include "src/sim/baseline_controller.hpp"
#include "src/sim/simulate.hpp"

namespace ftaudit::sim {

/// What the baselines' own checks read: per sampling instant, rbfnn's weight norms |W_1|, |W_2|
/// and the sigma-modification bounds |S_i| |s_i| / sigma; fteso's and fts's V (Lyapunov).
struct BaselineTrace {
  std::vector<double> t, V, norm_W1, norm_W2, bound_W1, bound_W2;
};

struct BaselineResult {
  RunResult run;
  BaselineTrace trace;
};

/// The controller of s (validate() first).
BaselineController make_baseline_controller(const Scenario& s);

/// Runs a baseline scenario (validate() first; InvalidParameter for a design that is not a
/// baseline). controller: the parts to run (a mutated twin), default make_baseline_controller(s).
/// sim.monitor = continuous | sampled runs on the event machinery of src/sim/simulate_baseline_adaptive.cpp.
BaselineResult simulate_baseline(const Scenario& s, bool record = true, const BaselineController* controller = nullptr);

namespace detail {
/// Continuous and sampled monitoring (src/sim/simulate_baseline_adaptive.cpp): fills out.run and out.trace.
void simulate_baseline_adaptive(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record);
}  // namespace detail

}  // namespace ftaudit::sim
