// libFuzzer: `--set key=value` (sim::set_value, src/scenario/keys.cpp). Input: "key=value",
// split at the first '=' as the simulate CLI does; applied to the default scenario of each
// example, then validate(), the TOML round trip and the finite JSON of an accepted scenario.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  if (size > 4096) return 0;
  const std::string kv(fuzz::as_text(data, size));
  const auto eq = kv.find('=');
  if (eq == std::string::npos) return 0;  // the CLI refuses it before set_value
  for (auto ex : {sim::Example::numerical, sim::Example::robot_arm, sim::Example::chain, sim::Example::motor_arm}) {
    fuzz::run_guarded([&] {
      sim::Scenario s = sim::default_scenario(ex);
      sim::set_value(s, kv.substr(0, eq), kv.substr(eq + 1));
      fuzz::check_scenario(s);
    });
  }
  return 0;
}
