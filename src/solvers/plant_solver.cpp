// The factory of the plant solvers (plant_solver.hpp): one implementation per file.
#include "src/solvers/plant_solver.hpp"

#include "src/solvers/backends.hpp"
#include "src/solvers/interior_checks.hpp"

namespace ftaudit::sim {

std::string to_string(PlantSolverKind k) {
  switch (k) {
    case PlantSolverKind::cvode_adams:
      return "cvode-adams";
    case PlantSolverKind::cvode_bdf:
      return "cvode-bdf";
    case PlantSolverKind::erk:
      return "erk";
    case PlantSolverKind::naive:
      return "naive";
    case PlantSolverKind::dopri5:
      return "dopri5";
  }
  return "?";
}

std::string failure_text(const PlantSolver& S, int flag, const std::string& what, const std::string& where) {
  const std::string& m = S.message();
  return what + " returned " + S.code_name(flag) + where + (m.empty() ? "" : " (" + m + ")");
}

std::string step_budget_message(long max_steps) {
  return "more than max_steps = " + std::to_string(max_steps) + " steps in total";
}

namespace {
std::unique_ptr<PlantSolver> make_bare(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  if (s.kind == PlantSolverKind::erk) return make_erk_solver(s, sys, ctx);
  if (s.kind == PlantSolverKind::dopri5) return make_dopri5_solver(s, sys);
  if (s.kind == PlantSolverKind::naive) return make_naive_solver(s, sys, ctx);
  return make_cvode_solver(s, sys, ctx);
}
}  // namespace

std::unique_ptr<PlantSolver> make_plant_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx) {
  if (s.interior_checks == 0 || s.root_directions.empty()) return make_bare(s, sys, ctx);
  return std::make_unique<InteriorChecks>(s, sys, make_bare(s, sys, ctx));
}

}  // namespace ftaudit::sim
