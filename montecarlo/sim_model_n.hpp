#pragma once
// The sweep Model on the closed loop of order n (src/sim/simulate_n.hpp: examples chain and
// motor-arm), the counterpart of montecarlo/sim_model.hpp for n >= 3.
//
// Sample coordinates:
//   e1  -> init.x1 = x_d(0) + e1
//   e2  -> init.x2 = alpha_1(x1(0), 0) + e2      (alpha_1 of the order-n laws, src/control/backstepping_n.hpp)
//   e3 .. en -> init.e3 .. init.en               (x_i(0) = alpha_{i-1}(x(0), 0) + e_i: src/scenario/components.hpp)
//   any other name is a scenario key, set directly and first.
// The default admissible set (Theorem 2, for any n): e_i in (-k_ai, k_bi) for i = 1..n, each
// shrunk by the relative margin (montecarlo/sim_model.hpp admissible_space), d_hat(0) in [-1, 1].
//
// Metrics per sample (order_n_metric_names): margin_e1 .. margin_en (the smallest distance of
// e_i to its barrier at the sampling instants and at the crossing that stopped the run: <= 0 is a
// violation), max_abs_e1 .. max_abs_en, the settling bands of e1, the observer's settling time,
// events, min_inter_event_s, max_abs_u, max_abs_alpha (over alpha_1..alpha_{n-1}),
// min_abs_e1_at_sample, e1_sign_changes, worst_step_residual (over steps 1..n-1),
// worst_eq57_residual, t_final, zeno, zeno_t (montecarlo/zeno.hpp on the update instants),
// zeno_x1 .. zeno_xn (the state at zeno_t: where the Zeno guard stopped the run, or the last
// output row at or before zeno_t of the run again with its trajectory).
// A sample's overrides go through sim::set_value as %.17g text, so `ftaudit simulate --replay
// DIR:INDEX` reproduces the row.
#include <string>
#include <vector>

#include "montecarlo/sweep.hpp"
#include "montecarlo/zeno.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/simulate_n.hpp"

namespace ftaudit::montecarlo {

/// The metric columns of an order-n sweep, for plant order n (2..6).
std::vector<std::string> order_n_metric_names(int n);

/// The metrics of one order-n run `r` of scenario `s`, in the order of
/// order_n_metric_names(r.summary.n). A flagged run that the Zeno guard did not stop is run
/// again with its trajectory for zeno_x1 .. zeno_xn.
SampleResult metrics_of_n(const sim::Scenario& s, const sim::RunResultN& r, const ZenoOptions& zeno);

/// The Model that sweeps `space` around an order-n `base` (sim::is_order_n(base.example)).
Model make_sim_model_n(const sim::Scenario& base, const SampleSpace& space, const ZenoOptions& zeno = {});

}  // namespace ftaudit::montecarlo
