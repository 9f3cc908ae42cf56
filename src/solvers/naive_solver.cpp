// The in-run baseline of bench/ (PlantSolverKind::naive): CVODE BDF with CVODE's own
// difference-quotient Jacobian (no analytic one is set), and the CVODE memory, matrix and
// linear solver freed and rebuilt at every restart instead of CVodeReInit.
#include <memory>

#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "src/solvers/backends.hpp"
#include "src/solvers/cvode_solver.hpp"

namespace ftaudit::sim {

namespace {

class NaiveSolver final : public CvodeSolver {
 public:
  using CvodeSolver::CvodeSolver;
  int restart(double t, const double* y) override {
    free();  // counts the steps, then rebuilds everything
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    LS_ = nullptr;
    A_ = nullptr;
    return init(t, y);
  }
};

}  // namespace

std::unique_ptr<PlantSolver> make_naive_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  return std::make_unique<NaiveSolver>(s, sys, ctx);
}

}  // namespace ftaudit::sim
