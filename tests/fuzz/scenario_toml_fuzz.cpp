// libFuzzer: the scenario TOML parser (configs/*.toml, --scenario, DIR/scenario.toml of --replay).
// Input: a TOML text, parsed over the numerical example's defaults; then validate(), the
// TOML round trip and the finite JSON of an accepted scenario (tests/fuzz/fuzz_common.hpp).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  if (size > 1 << 16) return 0;  // a config is small; bigger inputs only slow the search
  fuzz::run_guarded([&] {
    const sim::Scenario s =
        sim::parse_scenario_toml(fuzz::as_text(data, size), sim::default_scenario(sim::Example::numerical), "fuzz");
    fuzz::check_scenario(s);
  });
  return 0;
}
