#pragma once
// What the drivers do at an instant, whatever the integrator: check a Point (PointCheck),
// update the control (u = varpi(t_k), eq. 47, with the Zeno guard and the event budget of
// ControlUpdates), and hand points to the metrics (PointSink).
#include <string>

#include "src/scenario/scenario.hpp"
#include "src/sim/closed_loop_system.hpp"
#include "src/sim/control_updates.hpp"
#include "src/sim/point_check.hpp"
#include "src/sim/point_sink.hpp"
#include "src/sim/run_failure.hpp"

namespace ftaudit::sim {

class ControlLoop {
 public:
  ControlLoop(const Scenario& s, ClosedLoopSystem& sys, ControlUpdates& updates, RunFailure& failure,
              const PointCheck& check, PointSink& sink)
      : s_(s), sys_(sys), updates_(updates), failure_(failure), check_(check), sink_(sink) {}

  const Scenario& scenario() const { return s_; }
  ClosedLoopSystem& system() { return sys_; }
  RunFailure& failure() { return failure_; }
  PointSink& sink() { return sink_; }

  /// check_point() of p at the full state y; false: the run failed at t.
  bool check(double t, const double* y, const Point& p) {
    return accept_point(check_, failure_, t, y, sys_.full_n(), p);
  }
  /// Control update at t: u = varpi(t). With continuous monitoring the condition is checked
  /// again at once (zero thresholds: the infimum of eq. 47 is t itself, so the update repeats
  /// until the Zeno guard stops it). p: updated to the Point under the new u. false: stop.
  bool fire(double t, const double* y, Point& p);
  /// Records p (at the full state y) under the held u.
  void observe(const Point& p, const double* y, bool record) { sink_.point(p, y, sys_.u(), updates_.count(), record); }
  /// An output-grid point at t (yi: the integrator's state). false: stop.
  bool observe_grid(double t, const double* yi, bool record) { return sink_.grid(t, yi, updates_.count(), record); }

 private:
  const Scenario& s_;
  ClosedLoopSystem& sys_;
  ControlUpdates& updates_;
  RunFailure& failure_;
  const PointCheck& check_;
  PointSink& sink_;
};

/// What a driver reports besides the loop's state.
struct DriverStats {
  long steps = 0, restarts = 0;  // accepted integrator steps, restarts at control updates
  long interior_roots = 0;       // roots found inside a step by sim.event_checks
  std::string plant_solver;      // set once the integrator exists
};

/// One step at a time of an adaptive integrator (CVODE, ARKODE ERK, dopri5), the query
/// instants of the step answered from its interpolant (src/sim/adaptive_driver.cpp, on the
/// event loop of src/sim/event_driver.hpp).
/// settings: kind, rtol, atol, max_steps (n, roots and switches are the driver's).
bool run_adaptive(ControlLoop& loop, PlantSolverSettings settings, SUNContext ctx, bool record_trajectory,
                  DriverStats& stats);
/// Explicit Euler or RK4 at Ts, the trigger checked at every step (src/sim/fixed_step_driver.cpp).
bool run_fixed_step(ControlLoop& loop, bool record_trajectory, DriverStats& stats);

}  // namespace ftaudit::sim
