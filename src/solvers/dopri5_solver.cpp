// The dopri5 plant solver (dopri5_solver.hpp) for the state sizes the closed loops have.
#include "src/solvers/dopri5_solver.hpp"

#include <memory>
#include <stdexcept>
#include <string>

#include "src/solvers/backends.hpp"

namespace ftaudit::sim {

std::unique_ptr<PlantSolver> make_dopri5_solver(const PlantSolverSettings& s, OdeSystem& sys) {
  switch (s.n) {
    case 2:
      return std::make_unique<Dopri5<2>>(s, sys);
    case 3:
      return std::make_unique<Dopri5<3>>(s, sys);
    case 4:
      return std::make_unique<Dopri5<4>>(s, sys);
    case 5:  // the fteso baseline under continuous monitoring (x1, x2, z1..z3)
      return std::make_unique<Dopri5<5>>(s, sys);
    default:
      throw std::invalid_argument("dopri5 plant solver: n = " + std::to_string(s.n) + " (allowed: 2 to 5)");
  }
}

}  // namespace ftaudit::sim
