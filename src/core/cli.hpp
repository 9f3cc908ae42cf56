#pragma once
// The CLI's plug-in interface. Each folder registers its own subcommands on the
// one CLI11 App (src/app/main.cpp calls the register functions); a callback
// signals failure by throwing:
//   InvalidParameter -> exit 2 (message names field, value, allowed range)
//   SolverFailure    -> exit 1 (time, state, CVODE code)
//   CommandFailed    -> its own exit code
// and returns normally for success (exit 0).
#include <CLI/CLI.hpp>

namespace ftaudit {
namespace sim { void register_cli(CLI::App& app); }         // src/cli/simulate_cli.cpp
namespace lemmas { void register_cli(CLI::App& app); }      // lemmas/cli.cpp (lemmas, bounds)
namespace montecarlo { void register_cli(CLI::App& app); }  // montecarlo/cli.cpp (sweep, falsify, merge)
}  // namespace ftaudit
