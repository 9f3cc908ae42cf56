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
//   target       f = |m - target| (m = target_metric)   the inverse search (`ftaudit inverse`): a
//                                                      setting that reproduces a printed number
// The unit cube maps to the box through shifted_centre (piecewise linear, onto [0, 1]): u = 1/2
// goes to kCentre = 9/16 of each range, not to its middle. DIRECT's first points are the
// centre and the centre +- 1/3 along each axis; with the middle of each range, all but the
// two e1 points would start at e1 = 0 (the default e1 range is symmetric), where alpha_1 of
// eq. 32 is singular and the run fails (non_finite). 1/2 is no image of a DIRECT point
// ((2k+1) / (2 3^j) maps to 1/2 only for 4/9), so no evaluation is spent on it.
// An undefined value (failed run, fewer than two events) is penalised with a
// large finite f (NLopt needs numbers); a never-settled run gets f = -1e9 (the
// worst possible) and is reported as such. Every evaluation is recorded in
// index order, so DIR/samples.csv + DIR/scenario.toml replay each one, and the
// Monte Carlo baseline runs the same number of simulations with a sampler.
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "montecarlo/sweep.hpp"

namespace ftaudit::montecarlo {

enum class Objective { margin, inter_event, settling, target };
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
  std::string target_metric;     ///< Objective::target: the metric to bring to `target`
  double target = std::nan("");  ///< Objective::target: the printed number
  SampleSpace space;
};

/// Where the optimiser's u = 1/2 lands in each range (see the header comment).
inline constexpr double kCentre = 9.0 / 16.0;
/// The map [0, 1] -> [0, 1] of the header comment: 2 kCentre u below 1/2, linear to 1 above.
double shifted_centre(double u);

/// The sample of the optimiser's point u (one entry per coordinate, clamped to [0, 1]):
/// lo + shifted_centre(u) (hi - lo), clamped to [lo, hi] (a NaN entry of u counts as 0).
std::vector<double> box_point(const SampleSpace& space, const std::vector<double>& u);

/// f of a sample's metrics (see the header comment).
double objective_value(const FalsifyConfig& cfg, const SweepTable& t, const SampleRecord& r);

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
std::pair<std::uint64_t, double> best_of(const FalsifyConfig& cfg, const SweepTable& t);

}  // namespace ftaudit::montecarlo
