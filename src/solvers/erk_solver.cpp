// SUNDIALS ARKODE ERKStep as a plant solver (PlantSolverKind::erk): explicit Runge-Kutta,
// Dormand-Prince 5(4) (ARKODE_DORMAND_PRINCE_7_4_5) with Hermite dense output, root
// functions located by ARKODE, one internal step per step() call. Restart = ERKStepReset:
// a one-step method has no history to lose, and the last accepted step is the first one tried.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include "src/solvers/backends.hpp"
#include "src/solvers/sundials_codes.hpp"
#include "src/solvers/sundials_solver.hpp"

namespace ftaudit::sim {

namespace {

class ErkSolver final : public SundialsSolver {
 public:
  using SundialsSolver::SundialsSolver;
  ~ErkSolver() override {
    if (mem_) ERKStepFree(&mem_);
  }
  int init(double t0, const double* y0) override {
    load(y0);
    mem_ = ERKStepCreate(sys_rhs, t0, y_, ctx_);
    if (!mem_) return ARK_MEM_FAIL;
    int f = ERKStepSetErrHandlerFn(mem_, store_sundials_message, &msg_);
    if (f == ARK_SUCCESS) f = ERKStepSetUserData(mem_, user_data());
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

std::unique_ptr<PlantSolver> make_erk_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  return std::make_unique<ErkSolver>(s, sys, ctx);
}

}  // namespace ftaudit::sim
