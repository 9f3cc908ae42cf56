// Placeholder: replaced by the owner of this folder.
#include "src/core/cli.hpp"
#include "src/core/error.hpp"

namespace ftaudit::lemmas {

void register_cli(CLI::App& app) {
  auto* sub = app.add_subcommand("lemmas", "(not yet implemented)");
  sub->callback([] { throw CommandFailed("lemmas: not yet implemented"); });
}

}  // namespace ftaudit::lemmas
