#pragma once
// The closed loop between control updates, u held (eq. 1 with the FTDO, eq. 18):
//   x1' = f1(x1) + g1(x1) x2,   x2' = f2(x1, x2) + g2(x1, x2) u + d(t),
//   d_hat' = kd (c1 sig^iota(d~) + c2 sig^varsigma(d~))          (literal FTDO, coupled), or
//   z', d_hat' of the implementable FTDO (src/control/observer.hpp),
// its analytic Jacobian, and the root functions: the barrier margins of e1, e2 (eqs. 28-31),
// with continuous monitoring the event condition of eq. 47 and the adaptive thresholds'
// switching functions (eqs. 48-49). With the split observer the literal FTDO is not part of
// y: it is integrated on its own (src/observer/observer_track.hpp) and y = (x1, x2).
#include <array>

#include "src/control/observer.hpp"
#include "src/observer/observer_track.hpp"
#include "src/sim/point.hpp"
#include "src/sim/run_failure.hpp"
#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// What the closed loop is made of (all owned by the caller, alive for the run).
struct LoopModel {
  const Plant& truth;
  const VirtualLaw& law;
  const Trigger& trig;
  const Observer& obs;
  TrigMath trigm;
};

class ClosedLoopSystem final : public OdeSystem {
 public:
  /// full_n: 3 (x1, x2, d_hat) or 4 (with z); split: the literal FTDO integrated on its own.
  ClosedLoopSystem(const LoopModel& m, int full_n, bool split, RunFailure& failure);

  void rhs(double t, const double* y, double* yd) override;
  void jacobian(double t, const double* y, double* J) override;
  /// [0], [1] barrier margins, [2] the event condition (event_roots), then the switches.
  bool roots(double t, const double* y, double* g) override;

  /// Root functions: 2 (barriers) or 3 (and the event condition, continuous monitoring);
  /// switches: roots() also writes the trigger's switching functions.
  void set_roots(int nroots, bool switches) {
    nroots_ = nroots;
    switches_ = switches;
  }
  bool event_roots() const { return nroots_ == 3; }
  void set_track(ObserverTrack* track) { track_ = track; }
  ObserverTrack* track() const { return track_; }

  double u() const { return u_; }
  void hold(double u) { u_ = u; }
  int full_n() const { return n_; }
  int ny() const { return ny_; }
  bool split() const { return split_; }

  /// The full state (x1, x2, d_hat[, z]) at t from the integrator's y (split: d_hat from the
  /// observer track's dense output; ensure_observer(t) first).
  std::array<double, 4> full(double t, const double* y) const;
  /// full() for a failure report: d_hat is NaN where the observer has not reached t.
  std::array<double, 4> failure_state(double t, const double* y) const;
  /// Integrates the split observer up to t; false (and the run failed) on its failure.
  bool ensure_observer(double t, const double* y);
  /// The Point at (t, y) under the held u (y: the full state).
  const Point& point(double t, const double* y) const { return ev_.at(t, y, u_); }
  double d_at(double t, double x1, double x2) const { return ev_.d_at(t, x1, x2); }

  long rhs_evals() const { return rhs_evals_; }
  long root_evals() const { return root_evals_; }

 private:
  template <class Set>
  void jac(double t, const double* y, Set J) const;

  LoopModel m_;
  int n_;
  bool split_;
  int ny_;  // length of the integrator's state: 2 with the split observer, else n_
  RunFailure& failure_;
  PointEval ev_;
  ObserverTrack* track_ = nullptr;
  int nroots_ = 2;
  bool switches_ = false;
  double u_ = 0.0;
  long rhs_evals_ = 0, root_evals_ = 0;
};

}  // namespace ftaudit::sim
