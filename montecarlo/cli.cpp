// Placeholder: replaced by the owner of this folder.
#include "src/core/cli.hpp"
#include "src/core/error.hpp"

namespace ftaudit::montecarlo {

void register_cli(CLI::App& app) {
  auto* sub = app.add_subcommand("sweep", "(not yet implemented)");
  sub->callback([] { throw CommandFailed("sweep: not yet implemented"); });
}

}  // namespace ftaudit::montecarlo
