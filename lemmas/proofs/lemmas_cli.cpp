// Placeholder: replaced by the owner of this file.
#include "lemmas/proofs/lemmas_cli.hpp"

#include "src/core/error.hpp"

namespace ftaudit::lemmas {

void register_lemmas_cli(CLI::App& app) {
  auto* sub = app.add_subcommand("lemmas", "(not yet implemented)");
  sub->callback([] { throw CommandFailed("lemmas: not yet implemented"); });
}

}  // namespace ftaudit::lemmas
