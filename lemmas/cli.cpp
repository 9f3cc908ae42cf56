// Registers the lemmas folder's subcommands: `lemmas` (lemmas/proofs, owner of
// Lemmas 2-5), `bounds` (lemmas/bounds, Lemma 1 and Theorems 1-2) and `certify`
// (lemmas/reach, the validated enclosure of the sampled closed loop).
#include "src/core/cli.hpp"
#include "lemmas/bounds/bounds_cli.hpp"
#include "lemmas/proofs/lemmas_cli.hpp"
#include "lemmas/reach/certify_cli.hpp"

namespace ftaudit::lemmas {

void register_cli(CLI::App& app) {
  register_lemmas_cli(app);
  register_bounds_cli(app);
  register_certify_cli(app);
}

}  // namespace ftaudit::lemmas
