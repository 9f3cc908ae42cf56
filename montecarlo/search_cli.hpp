#pragma once
// `ftaudit falsify` and `ftaudit inverse` (montecarlo/search_cli.cpp): NLopt searches against
// Monte Carlo at the same number of simulations.
//   falsify  the worst case of one objective (margin, inter-event time, settling time) over
//            the admissible initial set, and whether it refutes the claim;
//   inverse  a setting of the parameters the paper leaves out that reproduces a printed number.
#include "src/core/cli.hpp"

namespace ftaudit::montecarlo {

void register_search_cli(CLI::App& app);

}  // namespace ftaudit::montecarlo
