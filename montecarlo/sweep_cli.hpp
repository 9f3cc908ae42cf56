#pragma once
// `ftaudit sweep` and `ftaudit merge` (montecarlo/sweep_cli.cpp):
//   sweep   Monte Carlo over Theorem 2's admissible initial set (samplers uniform | lhs | sobol),
//           deterministic in the thread count, sharded with --shard i/N, resumable after a
//           signal (--resume DIR); or, with --observer, the literal FTDO's error dynamics alone
//           over d~(0) in [1e-3, 1e9] (Theorem 1).
//   merge   combines shard directories into the single-run result.
#include "src/core/cli.hpp"

namespace ftaudit::montecarlo {

void register_sweep_cli(CLI::App& app);

}  // namespace ftaudit::montecarlo
