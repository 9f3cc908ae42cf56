#include "src/sim/plant_solver.hpp"

#include <algorithm>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "src/core/cvode_codes.hpp"

namespace ftaudit::sim {

std::string to_string(PlantSolverKind k) {
  switch (k) {
    case PlantSolverKind::cvode_adams: return "cvode-adams";
    case PlantSolverKind::cvode_bdf: return "cvode-bdf";
    case PlantSolverKind::erk: return "erk";
    case PlantSolverKind::naive: return "naive";
  }
  return "?";
}

namespace {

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

/// Vector, matrix and linear solver shared by the implementations.
class Base : public PlantSolver {
 public:
  Base(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) : s_(s), sys_(sys), ctx_(ctx) {
    y_ = N_VNew_Serial(s.n, ctx);
  }
  ~Base() override {
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (NLS_) SUNNonlinSolFree(NLS_);
    if (y_) N_VDestroy(y_);
    if (tmp_) N_VDestroy(tmp_);
  }
  Base(const Base&) = delete;
  Base& operator=(const Base&) = delete;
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
    msg_ = "more than max_steps = " + std::to_string(s_.max_steps) + " steps in total";
    return true;
  }
  PlantSolverSettings s_;
  OdeSystem& sys_;
  SUNContext ctx_;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  SUNNonlinearSolver NLS_ = nullptr;
  std::string msg_;
};

class Cvode final : public Base {
 public:
  using Base::Base;
  ~Cvode() override { free(); }

  int init(double t0, const double* y0) override {
    load(y0);
    mem_ = CVodeCreate(s_.kind == PlantSolverKind::cvode_adams ? CV_ADAMS : CV_BDF, ctx_);
    if (!mem_) return CV_MEM_FAIL;
    int f = CVodeSetErrHandlerFn(mem_, store_sundials_message, &msg_);
    if (f == CV_SUCCESS) f = CVodeInit(mem_, sys_rhs, t0, y_);
    if (f == CV_SUCCESS) f = CVodeSetUserData(mem_, &sys_);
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
  int step(double tout, double& t) override {
    msg_.clear();
    if (over_budget()) return CV_TOO_MUCH_WORK;
    return CVode(mem_, tout, y_, &t, CV_ONE_STEP);
  }
  int dense(double t, double* y) override {
    const int f = CVodeGetDky(mem_, t, 0, tmp());
    if (f == CV_SUCCESS) std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + s_.n, y);
    return f;
  }
  int root_info(int* found) override { return CVodeGetRootInfo(mem_, found); }
  int restart(double t, const double* y) override {
    if (s_.kind == PlantSolverKind::naive) {
      free();  // counts the steps, then rebuilds everything
      if (LS_) SUNLinSolFree(LS_);
      if (A_) SUNMatDestroy(A_);
      LS_ = nullptr;
      A_ = nullptr;
      return init(t, y);
    }
    accumulate();  // CVodeReInit resets the counters
    load(y);
    return CVodeReInit(mem_, t, y_);
  }
  long steps() const override {
    long ns = 0;
    if (mem_) CVodeGetNumSteps(mem_, &ns);
    return steps_ + ns;
  }
  std::string code_name(int code) const override { return cvode_name(code); }

 private:
  void accumulate() {
    long ns = 0;
    if (mem_ && cvode_ok(CVodeGetNumSteps(mem_, &ns))) steps_ += ns;
  }
  void free() {
    accumulate();
    if (mem_) CVodeFree(&mem_);
    mem_ = nullptr;
  }
  void* mem_ = nullptr;
  long steps_ = 0;
};

class Erk final : public Base {
 public:
  using Base::Base;
  ~Erk() override {
    if (mem_) ERKStepFree(&mem_);
  }
  int init(double t0, const double* y0) override {
    load(y0);
    mem_ = ERKStepCreate(sys_rhs, t0, y_, ctx_);
    if (!mem_) return ARK_MEM_FAIL;
    int f = ERKStepSetErrHandlerFn(mem_, store_sundials_message, &msg_);
    if (f == ARK_SUCCESS) f = ERKStepSetUserData(mem_, &sys_);
    if (f == ARK_SUCCESS) f = ERKStepSStolerances(mem_, s_.rtol, s_.atol);
    if (f == ARK_SUCCESS) f = ERKStepSetMaxNumSteps(mem_, std::max(1L, s_.max_steps));
    if (f == ARK_SUCCESS) f = ERKStepSetTableNum(mem_, ARKODE_DORMAND_PRINCE_7_4_5);
    const int nr = static_cast<int>(s_.root_directions.size());
    if (f == ARK_SUCCESS && nr > 0) {
      f = ERKStepRootInit(mem_, nr, sys_root);
      std::vector<int> dir = s_.root_directions;
      if (f == ARK_SUCCESS) f = ERKStepSetRootDirection(mem_, dir.data());
      if (f == ARK_SUCCESS) f = ERKStepSetNoInactiveRootWarn(mem_);
    }
    return f;
  }
  int step(double tout, double& t) override {
    msg_.clear();
    if (over_budget()) return ARK_TOO_MUCH_WORK;
    return ERKStepEvolve(mem_, tout, y_, &t, ARK_ONE_STEP);
  }
  int dense(double t, double* y) override {
    const int f = ERKStepGetDky(mem_, t, 0, tmp());
    if (f == ARK_SUCCESS) std::copy(N_VGetArrayPointer(tmp_), N_VGetArrayPointer(tmp_) + s_.n, y);
    return f;
  }
  int root_info(int* found) override { return ERKStepGetRootInfo(mem_, found); }
  int restart(double t, const double* y) override {
    // The last accepted step is the first one tried after the jump (the error test
    // shrinks it if the new right-hand side needs less); 0 = ARKODE's own estimate.
    double h = 0.0;
    int f = ERKStepGetLastStep(mem_, &h);
    if (f == ARK_SUCCESS) f = ERKStepSetInitStep(mem_, h > 0.0 ? h : 0.0);
    load(y);
    if (f == ARK_SUCCESS) f = ERKStepReset(mem_, t, y_);
    return f;
  }
  long steps() const override {
    long ns = 0;
    if (mem_) ERKStepGetNumSteps(mem_, &ns);  // not reset by ERKStepReset
    return ns;
  }
  std::string code_name(int code) const override { return arkode_name(code); }

 private:
  void* mem_ = nullptr;
};

}  // namespace

std::unique_ptr<PlantSolver> make_plant_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  if (s.kind == PlantSolverKind::erk) return std::make_unique<Erk>(s, sys, ctx);
  return std::make_unique<Cvode>(s, sys, ctx);
}

}  // namespace ftaudit::sim
