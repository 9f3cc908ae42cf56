#pragma once
// `ftaudit compare` (montecarlo/compare_cli.cpp): the comparison protocols of the proposed method
// against the baselines rbfnn, fts, fteso: documented (src/sim/compare.hpp) and tuned at equal
// effort (montecarlo/compare_tuned.hpp).
#include "src/core/cli.hpp"

namespace ftaudit::montecarlo {

void register_compare_cli(CLI::App& app);

}  // namespace ftaudit::montecarlo
