#pragma once
// `ftaudit certify` subcommand (lemmas/reach/certify_loop.hpp).
#include <CLI/CLI.hpp>

namespace ftaudit::lemmas {
void register_certify_cli(CLI::App& app);
}  // namespace ftaudit::lemmas
