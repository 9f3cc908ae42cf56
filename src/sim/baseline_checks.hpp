#pragma once
// Each comparison baseline checks its own promise, so that a comparison is never won against a
// broken competitor (docs/baselines.md):
//   rbfnn: the weights stay inside the sigma-modification bound
//          |W_i(t)| <= max(|W_i(0)|, max_{s <= t} |S_i(s)| |s_i(s)| / sigma) (1 + rel_slack)
//          at every sample, and e_1 enters its residual set (the 5 % band) and stays;
//   fts:   with d = 0, for initial errors e_1(0) = e_2(0) over decades, V(t)^{1-a} stays below
//          Bhat and Bernstein's V(0)^{1-a} - c (1 - a) t until V reaches v_floor
//          (src/control/fts_law.hpp), and the time to reach it grows with the initial error
//          (elasticity d ln T / d ln e(0) > 0 over every decade);
//   fteso: the observer alone (u = 0) from initial estimation errors of d over decades: each run
//          enters the band |d - z_2| <= band, and the extra time a decade more of initial error
//          costs shrinks geometrically (the last decade's at most `shrink` times the one before),
//          as it does for a fixed-time observer and not for one whose settling time grows without
//          bound with the initial error.
// A check takes the controller to test (a mutated twin) and returns a verdict with its figures.
#include <string>
#include <utility>
#include <vector>

#include "src/scenario/scenario.hpp"
#include "src/sim/baseline_controller.hpp"

namespace ftaudit::sim {

struct PromiseVerdict {
  bool holds = false;
  std::string why;                                      // what failed, or what held
  std::vector<std::pair<std::string, double>> figures;  // the measured quantities
};

/// rbfnn on scenario s (design rbfnn); controller: a twin, default the scenario's.
PromiseVerdict check_rbfnn_promise(const Scenario& s, const BaselineController* controller = nullptr,
                                   double rel_slack = 0.05);

struct FtsPromiseOptions {
  std::vector<double> initial_errors{0.005, 0.05, 0.5};
  double v_floor = 1e-8;  // V at which the run counts as settled
  double Ts = 1e-3;       // fixed-step RK4 with u = u_bar every Ts (close to continuous)
  double t_end = 4.0;
  double slack = 0.02;  // on V^{1-a}
};
/// fts on s with d = 0; control: the laws to run (a twin), default s.control. The promise is
/// always computed from s.control.
PromiseVerdict check_fts_promise(const Scenario& s, const FtsPromiseOptions& o = {},
                                 const ControlParams* control = nullptr);

struct EsoPromiseOptions {
  std::vector<double> initial_errors{1e1, 1e2, 1e3, 1e4, 1e5};
  double band = 1e-3;  // on |d - z_2|
  double t_end = 4.0;
  double shrink = 0.8;
};
/// fteso's observer (s.baseline, or eso: a twin) on the plant of s under u = 0.
PromiseVerdict check_fteso_promise(const Scenario& s, const EsoPromiseOptions& o = {},
                                   const FixedTimeEso* eso = nullptr);

}  // namespace ftaudit::sim
