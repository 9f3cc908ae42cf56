#pragma once
// `ftaudit compare` (src/cli/compare_cli.cpp): the documented comparison protocol of the
// proposed method against the baselines rbfnn, fts, fteso (src/sim/compare.hpp).
#include "src/core/cli.hpp"

namespace ftaudit::sim {

void register_compare_cli(CLI::App& app);

}  // namespace ftaudit::sim
