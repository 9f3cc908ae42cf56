#pragma once
// The tuned-at-equal-effort comparison protocol (docs/baselines.md): each baseline's gains
// optimised by NLopt to minimise one metric of its comparison record (src/sim/compare.hpp),
// iae_e1 or band_1pct_s, subject to
//   max|u|_baseline <= max|u|_proposed   and   int u^2 dt_baseline <= int u^2 dt_proposed
// on the same scenario, with the proposed method at its printed gains. The gains live in a box
// (tune_space), searched in [0, 1]^d (log scale where marked), from the documented defaults.
// The constraints enter as a penalty, gains the scenario refuses (e.g. e2(0) outside its barrier)
// count as failed runs; the result is the best *feasible* evaluation (or, with
// none, the least infeasible), whether the proposed method still wins, and by what ratio.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "src/sim/compare.hpp"

namespace ftaudit::montecarlo {

struct TuneParam {
  std::string key;  // a scenario key (control.k11, rbfnn.gamma, ...)
  double lo, hi;
  bool log;  // searched on a log scale
};
/// The box of method's gains: rbfnn (c1, c2, Gamma, sigma), fts (k11, k21, v), fteso (omega,
/// alpha, gamma of its observer; its laws are the proposed ones at their printed gains).
std::vector<TuneParam> tune_space(const std::string& method);

struct TuneConfig {
  std::string objective = "iae_e1";    // iae_e1 | band_1pct_s
  long budget = 40;                    // evaluations, 2..10000
  std::uint64_t seed = 1;              // nlopt_srand (stochastic algorithms)
  std::string algorithm = "LN_SBPLX";  // LN_SBPLX | LN_COBYLA | GN_CRS2_LM | GN_ISRES
};
/// Throws InvalidParameter naming the field (objective, budget, algorithm).
void check_tune_config(const TuneConfig& c);

/// One evaluation of the search, kept so that the report can show how the comparison varies
/// over the settings tried (docs/baselines.md, "The sensitivity of a comparison").
struct TuneEvaluation {
  std::vector<std::pair<std::string, double>> gains;
  bool ok = false;        // the scenario accepted the gains and the run finished
  bool feasible = false;  // ok, and within the proposed method's effort
  double iae_e1 = 0.0;
  std::optional<double> band_1pct_s;  // null: never entered
};

struct TuneResult {
  std::string method, objective;
  std::vector<TuneEvaluation> evaluated;              // every evaluation, in the search's order
  std::vector<std::pair<std::string, double>> gains;  // the best evaluation's
  sim::CompareRecord best;
  bool feasible = false;
  long evaluations = 0;
  std::string nlopt_result;
};

/// Tunes method (rbfnn | fts | fteso) on the documented scenario of ex, m against the effort
/// of proposed (its record on the same scenario).
TuneResult tune_baseline(const std::string& method, sim::Example ex, sim::Monitor m, const sim::CompareRecord& proposed,
                         const TuneConfig& c);

/// The scenario of method with gains applied (documented scenario, then key=value).
sim::Scenario tuned_scenario(const std::string& method, sim::Example ex, sim::Monitor m,
                             const std::vector<std::pair<std::string, double>>& gains);

/// {method, example, objective, gains, record, feasible, evaluations, nlopt_result, proposed,
/// baseline (null: the band never entered), ratio (baseline / proposed), proposed_wins, replay,
/// evaluated (every evaluation: gains, ok, feasible, iae_e1, band_1pct_s, and against the proposed
/// method the objective's ratio and proposed_wins; null for a run that failed), evaluated_summary}.
nlohmann::json to_json(const TuneResult& r, const sim::CompareRecord& proposed, sim::Example ex, sim::Monitor m);

/// Over the feasible evaluations of r: {feasible (count), proposed_wins (how many the proposed
/// method wins on r's objective), ratio_min, ratio_max (of baseline / proposed; null when none
/// has a ratio)}. The sensitivity of the comparison to the baseline's settings.
nlohmann::json evaluated_summary(const TuneResult& r, const sim::CompareRecord& proposed);

}  // namespace ftaudit::montecarlo
