#pragma once
// `ftaudit lemmas` subcommand.
#include <CLI/CLI.hpp>

namespace ftaudit::lemmas {
void register_lemmas_cli(CLI::App& app);
}  // namespace ftaudit::lemmas
