// The SUNDIALS callbacks of the plant solvers and the vectors, matrix and solvers they own
// (sundials_solver.hpp).
#include "src/solvers/sundials_solver.hpp"

#include <sunmatrix/sunmatrix_dense.h>

namespace ftaudit::sim {

int sys_rhs(sunrealtype t, N_Vector y, N_Vector yd, void* ud) {
  static_cast<OdeSystem*>(ud)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yd));
  return 0;
}
int sys_root(sunrealtype t, N_Vector y, sunrealtype* g, void* ud) {
  return static_cast<OdeSystem*>(ud)->roots(t, N_VGetArrayPointer(y), g) ? 0 : -1;
}
int sys_jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector) {
  SUNMatZero(J);
  static_cast<OdeSystem*>(ud)->jacobian(t, N_VGetArrayPointer(y), SM_DATA_D(J));
  return 0;
}

SundialsSolver::SundialsSolver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx)
    : s_(s), sys_(sys), ctx_(ctx), roots_only_(sys, s.root_directions.size(), s.switches) {
  y_ = N_VNew_Serial(s.n, ctx);
}

SundialsSolver::~SundialsSolver() {
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (NLS_) SUNNonlinSolFree(NLS_);
  if (y_) N_VDestroy(y_);
  if (tmp_) N_VDestroy(tmp_);
}

}  // namespace ftaudit::sim
