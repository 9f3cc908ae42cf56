#pragma once
// Closed loop of Zhang et al. (2025) for n = 2 on SUNDIALS CVODE:
//   plant    x1' = f1 + g1 x2,  x2' = f2 + g2 u + d          (eq. 1, Sec. 4)
//   errors   e1 = x1 - x_d,  e2 = x2 - alpha_1               (eq. 26)
//   laws     alpha_1 (eq. 32), u_bar (eq. 55), FTDO (eq. 18)
//   trigger  varpi (eq. 47), u = varpi(t_k) held, event when
//            |varpi(t) - u| >= rho |u| + h (eqs. 47-49)
// Monitoring: continuous (CVODE root-finding on the event condition, u held
// exactly, integrator restarted at each event), sampled (condition checked at
// t = k Ts), fixed-step (explicit Euler / RK4 at Ts, condition at each step).
// simulate() is thread-safe and deterministic: no globals, no static mutable
// state; each call owns its SUNContext and CVODE memory.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "src/scenario/scenario.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

class ObserverReferenceCache;

/// Test-only mutations of the reconstructed laws (mutated twins).
enum class Mutation {
  none,
  flip_alpha1_young_sign,  // alpha_1 with +(2r-1)/(2r) g1 e1 instead of -: eq. 33 must fail
  flip_ubar_cross_sign,    // u_bar with + (1/2r) Omega2^-1 Omega1 g1 e2: eq. 57 must fail
  unusable_grid_point,     // output-grid points after t = 1 s count as unusable: the run stops at
                           // the first (with RunOptions::threads = 2, the grid worker's failure)
};

struct RunOptions {
  bool record_trajectory = true;  // uniform grid sim.output_dt
  bool record_events = true;
  bool naive_baseline = false;    // BDF + dense Newton, CVODE memory rebuilt at each event
  bool check_consistency = false; // evaluate eq. 33 / 56 residuals at the grid points
  Mutation mutation = Mutation::none;
  /// sim.observer_splice: references shared between runs (a sweep's); nullptr = build one
  /// per run. The result is the same bits either way.
  ObserverReferenceCache* observer_cache = nullptr;
  /// 1: one thread. 2: the output grid's Points and metrics on a second thread (CVODE-type
  /// monitoring only; fixed-step runs stay on one). The result is the same bits either way.
  int threads = 1;
  /// threads = 2 and the worker met a grid point the run stops at: run again on one thread
  /// (the sequential result). false returns the two-thread attempt as it is (tests only:
  /// what the re-run repairs).
  bool grid_worker_rerun = true;
};

struct RunResult {
  Summary summary;
  Trajectory trajectory;  // empty unless RunOptions::record_trajectory
  std::vector<Event> events;  // empty unless RunOptions::record_events
};

/// Runs one scenario (validate() first: throws InvalidParameter before any work).
/// Solver failures, non-finite values and the Zeno guard come back as status.
RunResult simulate(const Scenario& s, const RunOptions& opt = {});

/// Throws SolverFailure when r.summary.status != ok (used by the CLI).
void raise_if_failed(const RunResult& r);

}  // namespace ftaudit::sim
