#pragma once
// The literal FTDO (eq. 18) of a scenario as its own observer track (src/observer/
// observer_track.hpp): d_hat(0) = init.dhat, the run's tolerances, t_end and step budget and
// sim.observer_solver. One construction for every loop that integrates the FTDO on its own
// (n = 2 with the split observer, its grid worker's twin, order n).
#include <memory>

#include "src/observer/observer_track.hpp"
#include "src/scenario/scenario.hpp"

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

}  // namespace ftaudit::sim
