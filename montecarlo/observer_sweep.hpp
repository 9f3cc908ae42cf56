#pragma once
// Fixed-time independence of the observer alone (Theorem 1, eqs. 18-24).
//
// With the literal FTDO (eq. 18), d_hat' = k_d (c1 sig^iota(d~) + c2 sig^varsigma(d~))
// and d~ = d - d_hat, the estimation error obeys
//     d~' = d'(t) - k_d ( c1 sig^iota(d~) + c2 sig^varsigma(d~) ),      0 < iota < 1 < varsigma,
// which does not involve the plant. Its settling time T_s(d~(0)) (first time after
// which |d~| stays within sim.observer_band * max|d|, found by CVODE root-finding on
// d~^2 - band^2) is measured for |d~(0)| log-spaced over [lo, hi] (default
// 1e-3 .. 1e9, 12 decades), both signs. Fixed-time stability (Lemma 1) means T_s is
// bounded uniformly: it saturates, and sup T_s <= T1 (the corrected T1 of the bounds
// issue, passed in). The finite-time baseline drops the varsigma term (c2 = 0), for
// which T_s ~ 2 |d~(0)|^(1-iota) / (k_d c1 (1-iota)) grows without bound. Both
// sweeps are judged by judge_independence (checks.hpp).
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <vector>

#include "src/scenario/scenario.hpp"

namespace ftaudit::montecarlo {

struct ObserverSweepConfig {
  double lo = 1e-3, hi = 1e9;  ///< range of |d~(0)|
  int per_decade = 2;
  std::optional<double> t1_bound_s;
  double horizon_s = 0.0;  ///< 0: the scenario's sim.t_end
};

struct ObserverRun {
  double d0 = 0.0;
  double settle_s = 0.0;  ///< +inf: not settled within the horizon
  double final_error = 0.0;
  long steps = 0;
  std::string status = "ok";  ///< ok | CVODE code name
};

/// One run of the error dynamics from d~(0) = d0; c2_on = false is the finite-time baseline.
ObserverRun observer_error_run(const sim::Scenario& s, double d0, bool c2_on, double horizon_s);

/// Both sweeps with verdicts and the runs themselves.
/// Throws InvalidParameter unless 0 < lo < hi < inf, 1 <= per_decade <= 100, literal FTDO.
void check_observer_config(const sim::Scenario& s, const ObserverSweepConfig& cfg);
nlohmann::json observer_sweep(const sim::Scenario& s, const ObserverSweepConfig& cfg);

}  // namespace ftaudit::montecarlo
