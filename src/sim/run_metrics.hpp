#pragma once
// The metrics of a run, from its evaluation points in time order: extremes of e1, e2 and
// their distance to the barriers (Theorem 2 (1)), enter-and-stay times of |e1| and |d~|
// (Theorems 1, 2), max |varpi| and its difference quotient, transversal zero crossings of
// e1, and the residuals of the Lyapunov steps: eq. 57 where eq. 50 holds, and with
// check_consistency eqs. 33 and 56. Optionally the trajectory on the output grid.
// One object is written by one thread only (the loop's, or the grid worker's).
#include <vector>

#include "src/scenario/scenario.hpp"
#include "src/sim/point.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

class RunMetrics {
 public:
  RunMetrics(const Scenario& s, const VirtualLaw& law, const Plant& truth, bool check_consistency);
  /// The point p at the full state y under u, after ne control updates; record: append it to
  /// the trajectory.
  void record(const Point& p, const double* y, double u, long ne, bool record);
  /// The metric fields of the summary (settling times only for a run that ended ok), with
  /// the trajectory moved into tr.
  Summary finish(bool run_ok, Trajectory& tr);

 private:
  double true_x1dot(const Point& p, const double* y) const;
  double true_x2dot(const Point& p, const double* y, double u) const;
  double eq57_residual(const Point& p, const double* y, double u, double x1dot) const;
  void consistency(const Point& p, const double* y, double u);

  const Scenario& s_;
  const VirtualLaw& law_;
  const Plant& truth_;
  bool truth_is_model_;  // no f/g mismatch: the true x1', x2' are the controller's (Point::E)
  bool check_consistency_;
  Summary sum_;
  Trajectory traj_;
  struct Samples {
    std::vector<double> t, abs_e1, abs_dtilde;  // at every evaluation point
  } pts_;
  double max_xd_ = 0.0, max_d_ = 0.0;
  struct Previous {  // the last point, for the difference quotient of varpi
    bool have = false;
    double t = 0.0, varpi = 0.0, rho = 0.0;
    long events = -1;
  } prev_;
  struct E1Sign {  // the last e1 and e1', for transversal crossings
    double e1 = 0.0, e1dot = 0.0, t = -1.0;
  } prev_e1_;
  long eq57_points_ = 0;
};

}  // namespace ftaudit::sim
