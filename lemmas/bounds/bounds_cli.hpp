#pragma once
// `ftaudit bounds` subcommand.
#include <CLI/CLI.hpp>

namespace ftaudit::lemmas {
void register_bounds_cli(CLI::App& app);
}  // namespace ftaudit::lemmas
