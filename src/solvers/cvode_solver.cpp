// SUNDIALS CVODE as a plant solver (cvode_solver.hpp): Adams or BDF, one step per call,
// restarted by CVodeReInit at every control event.
#include "src/solvers/cvode_solver.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "src/solvers/backends.hpp"
#include "src/solvers/sundials_codes.hpp"

namespace ftaudit::sim {

int CvodeSolver::init(double t0, const double* y0) {
  load(y0);
  mem_ = CVodeCreate(s_.kind == PlantSolverKind::cvode_adams ? CV_ADAMS : CV_BDF, ctx_);
  if (!mem_) return CV_MEM_FAIL;
  int f = CVodeSetErrHandlerFn(mem_, store_sundials_message, &msg_);
  if (f == CV_SUCCESS) f = CVodeInit(mem_, sys_rhs, t0, y_);
  if (f == CV_SUCCESS) f = CVodeSetUserData(mem_, user_data());
  if (f == CV_SUCCESS) f = CVodeSStolerances(mem_, s_.rtol, s_.atol);
  if (f == CV_SUCCESS) f = CVodeSetMaxNumSteps(mem_, std::max(1L, s_.max_steps));
  if (f == CV_SUCCESS && s_.kind == PlantSolverKind::cvode_adams) {
    if (!NLS_) NLS_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    f = CVodeSetNonlinearSolver(mem_, NLS_);
  } else if (f == CV_SUCCESS) {
    if (!A_) A_ = SUNDenseMatrix(s_.n, s_.n, ctx_);
    if (!LS_) LS_ = SUNLinSol_Dense(y_, A_, ctx_);
    f = CVodeSetLinearSolver(mem_, LS_, A_);
    if (f == CV_SUCCESS && s_.kind == PlantSolverKind::cvode_bdf) f = CVodeSetJacFn(mem_, sys_jac);
  }
  const int nr = static_cast<int>(s_.root_directions.size());
  if (f == CV_SUCCESS && nr > 0) {
    f = CVodeRootInit(mem_, nr, sys_root);
    std::vector<int> dir = s_.root_directions;
    if (f == CV_SUCCESS) f = CVodeSetRootDirection(mem_, dir.data());
    if (f == CV_SUCCESS) f = CVodeSetNoInactiveRootWarn(mem_);
  }
  return f;
}

int CvodeSolver::step(double tout, double& t) {
  msg_.clear();
  if (over_budget()) return CV_TOO_MUCH_WORK;
  return CVode(mem_, tout, y_, &t, CV_ONE_STEP);
}

int CvodeSolver::dense(double t, double* y) {
  const int f = CVodeGetDky(mem_, t, 0, tmp());
  if (f == CV_SUCCESS) std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + s_.n, y);
  return f;
}

int CvodeSolver::root_info(int* found) {
  return CVodeGetRootInfo(mem_, found);
}

int CvodeSolver::restart(double t, const double* y) {
  accumulate();  // CVodeReInit resets the counters
  load(y);
  return CVodeReInit(mem_, t, y_);
}

long CvodeSolver::steps() const {
  long ns = 0;
  if (mem_) CVodeGetNumSteps(mem_, &ns);
  return steps_ + ns;
}

std::string CvodeSolver::code_name(int code) const {
  return cvode_name(code);
}

void CvodeSolver::accumulate() {
  long ns = 0;
  if (mem_ && cvode_ok(CVodeGetNumSteps(mem_, &ns))) steps_ += ns;
}

void CvodeSolver::free() {
  accumulate();
  if (mem_) CVodeFree(&mem_);
  mem_ = nullptr;
}

std::unique_ptr<PlantSolver> make_cvode_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  return std::make_unique<CvodeSolver>(s, sys, ctx);
}

}  // namespace ftaudit::sim
