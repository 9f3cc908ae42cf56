#pragma once
// Closed loop of Zhang et al. (2025) for n = 2:
//   plant    x1' = f1 + g1 x2,  x2' = f2 + g2 u + d          (eq. 1, Sec. 4)
//   errors   e1 = x1 - x_d,  e2 = x2 - alpha_1               (eq. 26)
//   laws     alpha_1 (eq. 32), u_bar (eq. 55), FTDO (eq. 18)
//   trigger  varpi (eq. 47), u = varpi(t_k) held, event when
//            |varpi(t) - u| >= rho |u| + h (eqs. 47-49)
// Monitoring: continuous (root-finding on the event condition, u held exactly, integrator
// restarted at each event), sampled (condition checked at t = k Ts), fixed-step (explicit
// Euler / RK4 at Ts, condition at each step).
// simulate() composes the parts (docs/architecture.md): the closed-loop system
// (closed_loop_system.hpp), the control-update log (control_updates.hpp), the point check
// (point_check.hpp), the metrics (run_metrics.hpp) behind a point sink (point_sink.hpp,
// grid_worker.hpp), a driver (adaptive_driver.cpp on event_driver.hpp, fixed_step_driver.cpp) and the failure
// record (run_failure.hpp). It is thread-safe and deterministic: no globals, no static
// mutable state; each call owns its SUNContext and integrator memory.
#include <memory>
#include <vector>

#include "src/control/virtual_law.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

class ObserverReferenceCache;
class PointCheck;

struct RunOptions {
  bool record_trajectory = true;  // uniform grid sim.output_dt
  bool record_events = true;
  bool naive_baseline = false;     // BDF + dense Newton, CVODE memory rebuilt at each event
  bool check_consistency = false;  // evaluate eq. 33 / 56 residuals at the grid points
  /// sim.observer_splice: references shared between runs (a sweep's); nullptr = build one
  /// per run. The result is the same bits either way.
  ObserverReferenceCache* observer_cache = nullptr;
  /// 1: one thread. 2: the output grid's Points and metrics on a second thread (adaptive
  /// drivers only; fixed-step runs stay on one). The result is the same bits either way.
  int threads = 1;
};

struct RunResult {
  Summary summary;
  Trajectory trajectory;      // empty unless RunOptions::record_trajectory
  std::vector<Event> events;  // empty unless RunOptions::record_events
};

/// The parts of a run a mutated twin may replace (the tests build such twins): the virtual
/// laws and the rule that stops a run at an unusable point.
struct RunParts {
  VirtualLaw law;
  std::shared_ptr<const PointCheck> check;
};
/// make_law(s) and the standard PointCheck.
RunParts standard_parts(const Scenario& s);

/// Runs one scenario (validate() first: throws InvalidParameter before any work).
/// Solver failures, non-finite values and the Zeno guard come back as status.
RunResult simulate(const Scenario& s, const RunOptions& opt = {});
RunResult simulate(const Scenario& s, const RunOptions& opt, const RunParts& parts);
/// One attempt: with threads = 2, a grid point the run must stop at leaves the attempt as
/// it is (simulate() then runs the scenario again on one thread; this is what it repairs).
/// worker_failed: set when that happened.
RunResult simulate_attempt(const Scenario& s, const RunOptions& opt, const RunParts& parts, bool& worker_failed);

/// Throws SolverFailure when r.summary.status != ok (used by the CLI).
void raise_if_failed(const RunResult& r);

}  // namespace ftaudit::sim
