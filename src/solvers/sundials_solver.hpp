#pragma once
// What the SUNDIALS plant solvers (CVODE: cvode_solver.cpp, naive_solver.cpp; ARKODE ERKStep:
// erk_solver.cpp) share: the C callbacks that call the OdeSystem (y' = F(t, y), the root
// functions g(t, y), the dense Jacobian dF/dy), the system with its switching functions cut
// off (SUNDIALS locates the root functions alone), and the N_Vector, matrix and linear or
// nonlinear solver each implementation owns.
#include <algorithm>
#include <string>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// The SUNDIALS callbacks; user data = the OdeSystem.
int sys_rhs(sunrealtype t, N_Vector y, N_Vector yd, void* ud);
int sys_root(sunrealtype t, N_Vector y, sunrealtype* g, void* ud);
int sys_jac(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector, N_Vector, N_Vector);

/// The system as a SUNDIALS solver sees it: the wrapped roots() writes the root functions
/// and then the switching functions, of which CVODE and ARKODE get the first part alone.
class WithoutSwitches final : public OdeSystem {
 public:
  WithoutSwitches(OdeSystem& sys, std::size_t nr, std::size_t nw) : sys_(sys), nr_(nr), g_(nr + nw) {}
  void rhs(double t, const double* y, double* yd) override { sys_.rhs(t, y, yd); }
  bool roots(double t, const double* y, double* g) override {
    const bool ok = sys_.roots(t, y, g_.data());
    std::copy_n(g_.begin(), nr_, g);
    return ok;
  }
  void jacobian(double t, const double* y, double* J) override { sys_.jacobian(t, y, J); }

 private:
  OdeSystem& sys_;
  std::size_t nr_;
  std::vector<double> g_;
};

/// Vector, matrix and linear solver shared by the implementations.
class SundialsSolver : public PlantSolver {
 public:
  SundialsSolver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx);
  ~SundialsSolver() override;
  SundialsSolver(const SundialsSolver&) = delete;
  SundialsSolver& operator=(const SundialsSolver&) = delete;
  double* y() override { return N_VGetArrayPointer(y_); }
  const std::string& message() const override { return msg_; }

 protected:
  void load(const double* y0) { std::copy(y0, y0 + s_.n, N_VGetArrayPointer(y_)); }
  N_Vector tmp() {
    if (!tmp_) tmp_ = N_VNew_Serial(s_.n, ctx_);
    return tmp_;
  }
  N_Vector tmp_ = nullptr;
  /// One-step mode: SUNDIALS counts its mxstep per call, so the run's budget is kept here.
  bool over_budget() {
    if (steps() < s_.max_steps) return false;
    msg_ = step_budget_message(s_.max_steps);
    return true;
  }
  /// The user data of the SUNDIALS callbacks.
  void* user_data() { return s_.switches ? static_cast<OdeSystem*>(&roots_only_) : &sys_; }
  PlantSolverSettings s_;
  OdeSystem& sys_;
  SUNContext ctx_;
  WithoutSwitches roots_only_;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  SUNNonlinearSolver NLS_ = nullptr;
  std::string msg_;
};

}  // namespace ftaudit::sim
