#pragma once
// One interface for the integrator of the closed loop between control events:
//   y' = F(t, y)   (u held, so F is smooth between events and jumps at them),
//   g(t, y) = 0    root functions located by the solver (barrier margins, eq. 47's condition),
// restarted at every control event, where u (hence F) jumps.
// Implementations, one per file under src/solvers/ (one contract suite,
// tests/solvers/plant_solver_test.cpp):
//   cvode-adams, cvode-bdf  cvode_solver.cpp: SUNDIALS CVODE linear multistep (bdf: dense
//                           Newton with the system's analytic Jacobian). Restart =
//                           CVodeReInit: the history is discarded and the order starts
//                           again at 1.
//   erk                     erk_solver.cpp: SUNDIALS ARKODE ERKStep, Dormand-Prince 5(4) with
//                           Hermite dense output. Restart = ERKStepReset: a one-step method
//                           has no history to lose, and the last accepted step is the first
//                           one tried.
//   naive (cvode-bdf)       naive_solver.cpp: the in-run baseline of bench/: difference-
//                           quotient Jacobian and CVODE memory freed and rebuilt at every event.
//   dopri5                  dopri5_solver.hpp: Boost.Odeint's Dormand-Prince 5(4) on std::array
//                           (no N_Vector calls), its order-4 continuous extension as
//                           interpolant, roots located on it by TOMS 748 (Boost.Math;
//                           root_locator.hpp) to CVODE's tolerance 100 eps (|t| + |h|), a jump
//                           of a root function through the zero of the switching function
//                           that causes it (settings' `switches`). Restart = the step size
//                           proposed last.
// Any of them wrapped by InteriorChecks (interior_checks.hpp, settings' interior_checks): the
// root functions also sampled inside each step, for the crossings a step steps over.
// Every return code is a SUNDIALS code (dopri5: numbered as CVODE's), named by code_name()
// (src/solvers/sundials_codes.hpp for the SUNDIALS ones).
#include <memory>
#include <string>
#include <vector>

#include <sundials/sundials_context.h>

namespace ftaudit::sim {

enum class PlantSolverKind { cvode_adams, cvode_bdf, erk, naive, dopri5 };
std::string to_string(PlantSolverKind);

/// The system the solver integrates (implemented by the closed loop).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual void rhs(double t, const double* y, double* yd) = 0;
  /// false: stop the integration (the solver returns its *_RTFUNC_FAIL code).
  virtual bool roots(double t, const double* y, double* g) = 0;
  /// Dense Jacobian dF/dy, column-major with leading dimension n (zeroed by the caller).
  virtual void jacobian(double t, const double* y, double* J) = 0;
};

struct PlantSolverSettings {
  PlantSolverKind kind = PlantSolverKind::cvode_adams;
  int n = 2;
  std::vector<int> root_directions;  // one per root function: -1, 0 or +1
  /// Switching functions: roots() writes them after the root functions. The system's
  /// promise: a root function jumps only where a switching function changes sign, and is
  /// continuous between. dopri5 then locates a root whose bracket holds such a sign change as
  /// the switch's zero (TOMS 748 on a continuous function) instead of bisecting the jump;
  /// CVODE and ARKODE are given the root functions alone.
  std::size_t switches = 0;
  double rtol = 1e-8, atol = 1e-10;
  long max_steps = 5000000;  // accepted steps in total, over every restart
  /// K >= 2: the root functions are also evaluated at K - 1 instants inside each step, and a
  /// crossing there is located and returned as a root (interior_checks.hpp); 0: step ends only.
  int interior_checks = 0;
};

class PlantSolver {
 public:
  virtual ~PlantSolver() = default;
  /// All return SUNDIALS codes (>= 0: success; 2 = root found).
  virtual int init(double t0, const double* y0) = 0;
  /// One internal step towards tout (t: the step's end, or a root inside it).
  virtual int step(double tout, double& t) = 0;
  /// The solver's interpolant at t inside the last step (CVodeGetDky / ERKStepGetDky, k = 0).
  virtual int dense(double t, double* y) = 0;
  virtual int root_info(int* found) = 0;
  virtual int restart(double t, const double* y) = 0;
  /// The state at the time last returned by step() (length n).
  virtual double* y() = 0;
  virtual long steps() const = 0;  // accepted steps since construction
  virtual std::string code_name(int code) const = 0;
  /// The solver's own message for the last failure ("" if none).
  virtual const std::string& message() const = 0;
  /// Roots found inside a step by interior checks, which the step-end test alone missed.
  virtual long interior_roots() const { return 0; }
};

/// The message of every plant solver that has used up sim.max_steps.
std::string step_budget_message(long max_steps);
/// How a failed call of S reads in a run's failure: "WHAT returned CODE_NAME[WHERE][ (S's message)]".
std::string failure_text(const PlantSolver& S, int flag, const std::string& what, const std::string& where = "");

std::unique_ptr<PlantSolver> make_plant_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx);

}  // namespace ftaudit::sim
