#pragma once
// Falsification: derivative-free global optimisation over the admissible set
// looking for a counterexample to Theorem 2 (NLopt, Johnson; GN_DIRECT_L,
// GN_CRS2_LM, GN_ISRES with a fixed nlopt_srand seed).
//
// Objectives (minimised over the unit cube u in [0,1]^d, sample = lo + u (hi - lo)):
//   margin       f = min(margin_e1, margin_e2)        a value <= 0 refutes the constraints
//   inter_event  f = min_inter_event_s                  -> 0 would refute eq. 70 (continuous monitoring)
//   settling     f = -T_s (T_s = the settling metric)   maximises the settling time; T_s > T refutes
//                                                      fixed-time convergence within T (eq. 68)
// An undefined value (failed run, fewer than two events) is penalised with a
// large finite f (NLopt needs numbers); a never-settled run gets f = -1e9 (the
// worst possible) and is reported as such. Every evaluation is recorded in
// index order, so DIR/samples.csv + DIR/scenario.toml replay each one, and the
// Monte Carlo baseline runs the same number of simulations with a sampler.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "montecarlo/sweep.hpp"

namespace ftaudit::montecarlo {

enum class Objective { margin, inter_event, settling };
/// f of a run that never settles within the horizon (settling objective): the worst possible.
inline constexpr double kNeverSettledF = -1e9;
Objective parse_objective(const std::string& name);
std::string to_string(Objective o);

struct FalsifyConfig {
  Objective objective = Objective::margin;
  std::string algorithm = "GN_DIRECT_L";  ///< GN_DIRECT_L | GN_CRS2_LM | GN_ISRES
  std::uint64_t budget = 200;             ///< simulations
  std::uint64_t seed = 1;                 ///< nlopt_srand
  std::string settle_metric = "band_1pct_s";
  SampleSpace space;
};

/// f of a sample's metrics (see the header comment).
double objective_value(Objective o, const SweepTable& t, const SampleRecord& r, const std::string& settle_metric);

struct FalsifyResult {
  SweepTable evaluations;  ///< index = evaluation number
  std::uint64_t best = 0;  ///< index of the best (lowest f) evaluation
  double best_f = 0.0;
  std::string nlopt_result;
  double wall_s = 0.0;
};

/// Runs the optimiser serially (NLopt is sequential). Throws InvalidParameter on bad config.
/// Throws InvalidParameter on a bad space, budget (2..1e7) or algorithm, before any work.
void check_falsify_config(const FalsifyConfig& cfg);
FalsifyResult falsify(const FalsifyConfig& cfg, const Model& model);

/// Lowest f over a table (index, f); NaN if empty.
std::pair<std::uint64_t, double> best_of(Objective o, const SweepTable& t, const std::string& settle_metric);

}  // namespace ftaudit::montecarlo
