#pragma once
// The implementations behind make_plant_solver() (plant_solver.hpp), one per file:
// cvode_solver.cpp, naive_solver.cpp, erk_solver.cpp, dopri5_solver.cpp.
#include <memory>

#include <sundials/sundials_context.h>

#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// cvode-adams, cvode-bdf: SUNDIALS CVODE.
std::unique_ptr<PlantSolver> make_cvode_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx);
/// naive: CVODE BDF with a difference-quotient Jacobian, rebuilt at every restart (bench/).
std::unique_ptr<PlantSolver> make_naive_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx);
/// erk: SUNDIALS ARKODE ERKStep, Dormand-Prince 5(4).
std::unique_ptr<PlantSolver> make_erk_solver(const PlantSolverSettings& s, OdeSystem& sys, SUNContext ctx);
/// dopri5: Boost.Odeint's Dormand-Prince 5(4), s.n = 2, 3 or 4.
std::unique_ptr<PlantSolver> make_dopri5_solver(const PlantSolverSettings& s, OdeSystem& sys);

}  // namespace ftaudit::sim
