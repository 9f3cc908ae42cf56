// Placeholder: replaced by the owner of this folder.
#include "src/core/cli.hpp"
#include "src/core/error.hpp"

namespace ftaudit::sim {

void register_cli(CLI::App& app) {
  auto* sub = app.add_subcommand("simulate", "(not yet implemented)");
  sub->callback([] { throw CommandFailed("simulate: not yet implemented"); });
}

}  // namespace ftaudit::sim
