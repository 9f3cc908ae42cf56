#pragma once
// The over-initial-states comparison protocol (docs/baselines.md): the proposed method at its
// printed gains and each baseline at its tuned gains (montecarlo/compare_tuned.hpp) from the same
// initial states, a Sobol sweep of Theorem 2's admissible set (e1(0), e2(0) with e2(0) taken
// against the proposed alpha_1, each shrunk by `margin`; montecarlo/sim_model.hpp). Per baseline
// and ranked metric: how often the proposed method is strictly better, with a Wilson 95 %
// interval. A state a baseline refuses (its e2(0) outside its barrier at its gains) or where
// either run fails is counted apart, not as a win of either side.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "src/sim/compare.hpp"

namespace ftaudit::montecarlo {

struct SweepCompareConfig {
  std::uint64_t n = 16;  // initial states, 1..100000
  std::uint64_t seed = 1;
  double margin = 0.1;
};
/// Throws InvalidParameter naming the field (--n, margin).
void check_sweep_compare_config(const SweepCompareConfig& c);

/// Wilson score interval (95 %) of wins out of n (n > 0).
std::pair<double, double> wilson95(long wins, long n);

/// The sweep for one example: baselines with their gains (method, key = value list).
nlohmann::json sweep_compare(
    sim::Example ex, sim::Monitor m,
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>& tuned,
    const SweepCompareConfig& c);

}  // namespace ftaudit::montecarlo
