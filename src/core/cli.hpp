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
namespace sim {
void register_cli(CLI::App& app);
}  // namespace sim
namespace lemmas {
void register_cli(CLI::App& app);
}  // namespace lemmas
namespace montecarlo {
void register_cli(CLI::App& app);
}  // namespace montecarlo
}  // namespace ftaudit
