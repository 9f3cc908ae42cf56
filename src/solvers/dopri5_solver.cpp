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
    case 5:  // the fteso baseline under continuous monitoring (x1, x2, z1..z3); order 5
      return std::make_unique<Dopri5<5>>(s, sys);
    case 6:  // the order-n loop under continuous monitoring: n = 6, or n = 4 with (d_hat, z)
      return std::make_unique<Dopri5<6>>(s, sys);
    case 7:
      return std::make_unique<Dopri5<7>>(s, sys);
    case 8:
      return std::make_unique<Dopri5<8>>(s, sys);
    default:
      throw std::invalid_argument("dopri5 plant solver: n = " + std::to_string(s.n) + " (allowed: 2 to 8)");
  }
}

}  // namespace ftaudit::sim
