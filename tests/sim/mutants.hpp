#pragma once
// Mutated twins of a run's parts (RunParts, src/sim/simulate.hpp), for tests only: each
// replaces one component, so production code carries no test-only branch.
#include <memory>
#include <vector>

#include "src/sim/point_check.hpp"
#include "src/sim/simulate.hpp"
#include "src/sim/simulate_n.hpp"

namespace ftaudit::sim::mutants {

/// alpha_1 with +(2r-1)/(2r) g1 e1 instead of -: eq. 33 must fail.
inline RunParts flipped_alpha1_young_sign(const Scenario& s) {
  RunParts p = standard_parts(s);
  p.law.young_sign = +1.0;
  return p;
}

/// u_bar with + (1/2r) Omega2^-1 Omega1 g1 e2: eq. 57 must fail.
inline RunParts flipped_ubar_cross_sign(const Scenario& s) {
  RunParts p = standard_parts(s);
  p.law.cross_sign = +1.0;
  return p;
}

/// Output-grid points after t = 1 s are unusable: the run stops at the first (with
/// threads = 2, the grid worker's failure).
class UnusableGridPointAfter1s final : public PointCheck {
 public:
  using PointCheck::PointCheck;
  std::optional<Unusable> unusable(const double* y, int n, const Point& p, bool grid) const override {
    if (grid && p.t > 1.0) return Unusable{"an output-grid point after t = 1 s (mutant unusable_grid_point)", false};
    return PointCheck::unusable(y, n, p, grid);
  }
};
inline RunParts unusable_grid_point(const Scenario& s) {
  RunParts p = standard_parts(s);
  p.check = std::make_shared<const UnusableGridPointAfter1s>(p.law);
  return p;
}

/// A plant solver that reports every root halfway between the start of the step that found it
/// and the root (the state there from the solver's interpolant): events are not located. The
/// order-n loop's event check (EventBracket) must see it.
class MidStepRootSolver final : public PlantSolver {
 public:
  explicit MidStepRootSolver(std::unique_ptr<PlantSolver> inner, int n) : in_(std::move(inner)), y_(n) {}
  int init(double t0, const double* y0) override {
    t_ = t0;
    return in_->init(t0, y0);
  }
  int step(double tout, double& t) override {
    const double start = t_;
    const int flag = in_->step(tout, t);
    mid_ = false;
    if (flag == 2 && t > start) {  // CV_ROOT_RETURN
      const double tm = 0.5 * (start + t);
      if (in_->dense(tm, y_.data()) >= 0) {
        t = tm;
        mid_ = true;
      }
    }
    t_ = t;
    return flag;
  }
  int dense(double t, double* y) override { return in_->dense(t, y); }
  int root_info(int* found) override { return in_->root_info(found); }
  int restart(double t, const double* y) override {
    t_ = t;
    return in_->restart(t, y);
  }
  double* y() override { return mid_ ? y_.data() : in_->y(); }
  long steps() const override { return in_->steps(); }
  std::string code_name(int code) const override { return in_->code_name(code); }
  const std::string& message() const override { return in_->message(); }

 private:
  std::unique_ptr<PlantSolver> in_;
  std::vector<double> y_;
  double t_ = 0.0;
  bool mid_ = false;
};
inline PartsN mid_step_roots() {
  PartsN p;
  p.solver = [](const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) -> std::unique_ptr<PlantSolver> {
    return std::make_unique<MidStepRootSolver>(make_plant_solver(s, sys, ctx), s.n);
  };
  return p;
}

}  // namespace ftaudit::sim::mutants
