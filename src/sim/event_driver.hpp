#pragma once
// The event loop of every adaptively integrated run (continuous monitoring, and sampled
// monitoring of the n = 2 loop and the loop of order n), whatever the closed loop: one internal
// step of an adaptive plant integrator (CVODE, ARKODE ERK, dopri5; src/solvers/plant_solver.hpp)
// at a time. Every query instant inside a step (output grid, sampling instants, t_end:
// OutputSchedule) is answered from the integrator's interpolant, in time order, before a root
// found in the step is acted on; a root after t_end is not. The loop decides what an instant
// means. When it updates the control there, the integrator restarts at that instant from the
// state it was given, and the rest of the step is discarded.
// The loops it drives: the n = 2 loop (src/sim/adaptive_driver.cpp), the loop of order n
// (src/sim/simulate_n_adaptive.cpp) and the comparison baselines
// (src/sim/simulate_baseline_adaptive.cpp).
#include "src/sim/output_schedule.hpp"
#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// What a closed loop does at the instants drive() hands it.
class DrivenLoop {
 public:
  /// go: carry on; stop: the run ended or failed (the loop has recorded why); restart: the
  /// control changed at the instant, so the integrator restarts there.
  enum class Next { go, stop, restart };
  /// A query instant: on the output grid, a sampling instant, and whether it is t_end.
  struct Query {
    double t;
    bool output, sample, last;
  };

  virtual ~DrivenLoop() = default;
  /// After each step to tr: false when a callback failed the run (an observer track, a sink).
  virtual bool step_ok(double tr, const double* y) = 0;
  /// A query instant inside the step; y: the interpolant there.
  virtual Next at_query(const Query& q, const double* y) = 0;
  /// The step ended at a root at tr (before t_end): found[i] != 0 for the root functions
  /// (PlantSolverSettings::root_directions) that vanish there.
  virtual Next at_root(double tr, const double* y, const int* found) = 0;
  /// A solver call (what) returned the failure flag at t, y: the run fails, named.
  virtual void solver_failed(int flag, const char* what, double t, const double* y) = 0;
};

/// Steps S (initialised by the caller; n states, nroots root functions) until every instant
/// of sched is answered (true) or the loop or the solver stopped the run (false).
/// restarts: the control updates that restarted S.
bool drive(PlantSolver& S, int n, int nroots, OutputSchedule& sched, DrivenLoop& loop, long& restarts);

}  // namespace ftaudit::sim
