#pragma once
// Confronts the corrected settling-time bounds with the reference closed loop
// (src/sim/simulate.hpp) at the scenario's initial state.
//
// Claims checked, for each theta in {0.25, 0.5, 0.75, 0.9}:
//   observer   (Theorem 1, corrected): |dt(t)| <= dtbar(theta) := sqrt(2 V_d*) for
//              every t >= T1(theta). Measured: t_reach = first grid time from which
//              |d - d^| stays <= dtbar.hi. verdict "holds" iff t_reach <= T1.hi,
//              "violated" otherwise (also when |dt| never settles below dtbar), and
//              "beyond_horizon" when T1.hi >= the simulated horizon.
//              The run's band settling time (observer_settling_s, band
//              sim.observer_band max|d|) is compared with T1 too; the theorem
//              implies it only when the band contains the residual set (band >= dtbar):
//              "band_implied_by_theorem" says which.
//   controller (Theorem 2, corrected): V(t) <= V*(theta) for t >= T1 + T (eq. 60 only
//              holds after T1). Measured: t_reach of the BLF V(t); same verdicts,
//              with the precondition that max|e_2| <= barrier_frac k_2 over the run
//              (rho was bounded there): "precondition_ok". The e1 band settling time
//              (settling_time_e1_s) is compared likewise.
// A violation is a finding (numerical evidence from one run, reported with the
// run's numbers), never a reason to change a bound.
#include <nlohmann/json_fwd.hpp>

#include "lemmas/bounds/bound_inputs.hpp"
#include "src/sim/simulate.hpp"

namespace ftaudit::lemmas::bounds {

/// First trajectory time from which v(t) stays <= level; nullopt if the last sample exceeds it.
std::optional<double> reach_time(const std::vector<double>& t, const std::vector<double>& v, double level);

/// The comparison for an existing run (its trajectory must be recorded).
nlohmann::json closed_loop_check(const BoundInputs& in, const nlohmann::json& report, const sim::RunResult& run);

/// Runs simulate(in.scenario) and compares.
nlohmann::json closed_loop_check(const BoundInputs& in, const nlohmann::json& report);

}  // namespace ftaudit::lemmas::bounds
