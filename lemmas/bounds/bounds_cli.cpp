// Placeholder: replaced by the owner of this file.
#include "lemmas/bounds/bounds_cli.hpp"

#include "src/core/error.hpp"

namespace ftaudit::lemmas {

void register_bounds_cli(CLI::App& app) {
  auto* sub = app.add_subcommand("bounds", "(not yet implemented)");
  sub->callback([] { throw CommandFailed("bounds: not yet implemented"); });
}

}  // namespace ftaudit::lemmas
