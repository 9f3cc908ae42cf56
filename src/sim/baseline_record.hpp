#pragma once
// What the two loops of a comparison baseline share (src/sim/simulate_baseline.cpp: fixed-step;
// src/sim/simulate_baseline_adaptive.cpp: continuous and sampled), in one place: the true plant
// (the scenario's truth: the loops integrate it), the trigger (eqs. 47-49: fteso's events), the
// control-update log (the Zeno guard and the event budget), and what the loop records:
//   at each point of its grid (the sampling instants, or k Ts from the solver's interpolant):
//     the state's finiteness and both barriers (a point outside one stops the run: non_finite),
//     the margins and max|e_i|, the values the settling times are taken from, the trace its own
//     checks read (BaselineTrace) and, when recording, at the points of the output grid
//     sim.output_dt, the trajectory but u (the loop pushes u after any update at that point);
//   each control update (a guard that stops the run there: zeno_guard);
//   the run's first failure (status, message, time, x1 and x2);
//   at the end, the n = 2 Summary: control updates, grid maxima, settling bands (ok runs).
#include <optional>
#include <string>
#include <vector>

#include "src/control/trigger.hpp"
#include "src/model/plant.hpp"
#include "src/scenario/scenario.hpp"
#include "src/sim/baseline_controller.hpp"
#include "src/sim/control_updates.hpp"
#include "src/sim/simulate_baseline.hpp"

namespace ftaudit::sim::detail {

class BaselineRecord {
 public:
  BaselineRecord(const Scenario& s, const BaselineController& c, BaselineResult& out, bool record);

  /// The true plant the loop integrates and the trigger it decides with (fteso's events).
  const Plant& truth() const { return truth_; }
  const Trigger& trigger() const { return trig_; }
  /// The controller at grid point t (y = x1, x2, xi...) under the held u, once the state is
  /// finite and inside both barriers; nullopt (after fail) otherwise. `where` names the point
  /// in the message ("a sampling instant", "a grid point").
  std::optional<BaselineController::Eval> check(double t, const double* y, double u, const char* where);
  /// Records grid point t with the controller's E and the control value varpi the loop may apply
  /// there, and (when recording and `on_trajectory`: a point of the output grid) its trajectory
  /// row but u; false (after fail) for a non-finite control.
  bool record(double t, const double* y, const BaselineController::Eval& E, double varpi, bool on_trajectory = true);
  /// A control update u at t (y: the state there) in the log; false (after fail) when a guard
  /// stops the run there.
  bool update(double t, double u, const double* y);
  void fail(RunStatus st, const std::string& msg, double t, const double* y);
  bool failed() const { return failed_; }
  /// The summary at the end of the run (solver name, integrator steps, rhs evaluations).
  void finish(const std::string& solver, long steps, long rhs_evals);

 private:
  const Scenario& s_;
  const BaselineController& c_;
  BaselineResult& out_;
  bool record_;
  Plant truth_;
  Trigger trig_;
  ControlUpdates updates_;
  struct Points {  // at the grid points
    std::vector<double> t, abs_e1, abs_dtilde;
    double max_xd = 0.0, max_d = 0.0;
  } pts_;
  bool failed_ = false;
};

}  // namespace ftaudit::sim::detail
