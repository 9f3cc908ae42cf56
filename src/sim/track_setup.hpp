#pragma once
// The literal FTDO (eq. 18) of a scenario as its own observer track (src/observer/
// observer_track.hpp): d_hat(0) = init.dhat, the run's tolerances, t_end and step budget and
// sim.observer_solver. One construction for every loop that integrates the FTDO on its own
// (n = 2 with the split observer, its grid worker's twin, order n); and the plant solver that
// goes with that choice, with its settings from the scenario (every adaptive loop, the
// baselines' too).
#include <memory>

#include "src/observer/observer_track.hpp"
#include "src/scenario/scenario.hpp"
#include "src/solvers/plant_solver.hpp"

namespace ftaudit::sim {

/// source: the plant whose d(t) the FTDO estimates.
inline std::unique_ptr<ObserverTrack> make_track(const Scenario& s, const Observer& obs, const Plant& source,
                                                 SUNContext ctx) {
  ObserverTrack::Tuning tuning;
  tuning.solver = s.sim.observer_solver;
  return std::make_unique<ObserverTrack>(ctx, obs, source,
                                         ObserverTrack::Settings{.dhat0 = s.init.dhat,
                                                                 .rtol = s.sim.rtol,
                                                                 .atol = s.sim.atol,
                                                                 .t_end = s.sim.t_end,
                                                                 .max_steps = s.sim.max_steps,
                                                                 .tuning = tuning});
}

/// The plant solver of sim.solver and sim.lmm. lmm = auto: Adams for the plant alone (the FTDO
/// on its own track: observer_on_its_own), BDF for the plant coupled with the stiff
/// implementable FTDO. Every loop that integrates the FTDO one way or the other (n = 2, order n).
inline PlantSolverKind plant_solver_kind(const Scenario& s, bool observer_on_its_own) {
  if (s.sim.solver == Solver::erk) return PlantSolverKind::erk;
  if (s.sim.solver == Solver::dopri5) return PlantSolverKind::dopri5;
  const bool bdf = s.sim.lmm == Lmm::bdf || (s.sim.lmm == Lmm::automatic && !observer_on_its_own);
  return bdf ? PlantSolverKind::cvode_bdf : PlantSolverKind::cvode_adams;
}

/// The plant solver's settings that come from the scenario alone: kind, the tolerances, the
/// step budget and sim.event_checks. The loop adds its state size, root functions and switches.
inline PlantSolverSettings plant_solver_settings(const Scenario& s, PlantSolverKind kind) {
  PlantSolverSettings ps;
  ps.kind = kind;
  ps.rtol = s.sim.rtol;
  ps.atol = s.sim.atol;
  ps.max_steps = s.sim.max_steps;
  ps.interior_checks = s.sim.event_checks;
  return ps;
}

}  // namespace ftaudit::sim
