// The subcommands of the Monte Carlo layer: `ftaudit compare` (montecarlo/compare_cli.hpp),
// `sweep` and `merge` (montecarlo/sweep_cli.hpp), `falsify` and `inverse`
// (montecarlo/search_cli.hpp).
#include "src/core/cli.hpp"
#include "montecarlo/compare_cli.hpp"
#include "montecarlo/search_cli.hpp"
#include "montecarlo/sweep_cli.hpp"

namespace ftaudit::montecarlo {

void register_cli(CLI::App& app) {
  register_compare_cli(app);
  register_sweep_cli(app);
  register_search_cli(app);
}

}  // namespace ftaudit::montecarlo
