#pragma once
// SUNDIALS CVODE as a plant solver, y' = F(t, y) with root functions g(t, y): variable-order
// linear multistep, cvode-adams (Adams-Moulton, fixed-point iteration) or cvode-bdf (BDF,
// dense Newton with the system's analytic Jacobian), one internal step per step() call.
// Restart = CVodeReInit: the history is discarded and the order starts again at 1.
#include <string>

#include "src/solvers/sundials_solver.hpp"

namespace ftaudit::sim {

class CvodeSolver : public SundialsSolver {
 public:
  using SundialsSolver::SundialsSolver;
  ~CvodeSolver() override { free(); }

  int init(double t0, const double* y0) override;
  int step(double tout, double& t) override;
  int dense(double t, double* y) override;
  int root_info(int* found) override;
  int restart(double t, const double* y) override;
  long steps() const override;
  std::string code_name(int code) const override;

 protected:
  /// Adds the steps of the current CVODE memory to the total, then frees it.
  void free();

 private:
  void accumulate();
  void* mem_ = nullptr;
  long steps_ = 0;
};

}  // namespace ftaudit::sim
