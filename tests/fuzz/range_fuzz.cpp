// libFuzzer: `sweep --range NAME=LO:HI|off` (montecarlo::apply_ranges). Input: one spec per
// line (a one-line input is the single spec of `--range`). The specs are applied to the
// sweep's default space (admissible_space, margin 0.05) of the numerical and robot-arm
// examples; an accepted space must have finite lo <= hi for every coordinate, and the
// scenario keys it sets, at lo and at hi, go through set_value (apply_overrides) and the
// scenario checks of tests/fuzz/fuzz_common.hpp.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "montecarlo/sim_model.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  if (size > 4096) return 0;
  std::vector<std::string> specs;
  std::istringstream in{std::string(fuzz::as_text(data, size))};
  for (std::string line; std::getline(in, line) && specs.size() < 8;) specs.push_back(line);
  if (specs.empty()) specs.push_back("");
  for (auto ex : {sim::Example::numerical, sim::Example::robot_arm}) {
    fuzz::run_guarded([&] {
      sim::Scenario base = sim::default_scenario(ex);
      montecarlo::apply_sweep_defaults(base);
      montecarlo::SampleSpace space = montecarlo::admissible_space(base, 0.05);
      montecarlo::apply_ranges(space, specs, base);
      for (const auto& c : space.coords)
        if (!std::isfinite(c.lo) || !std::isfinite(c.hi) || !(c.lo <= c.hi))
          fuzz::fail("accepted range with bad bounds for " + c.name);
      (void)montecarlo::set_keys_for(space);
      for (const auto& c : space.coords) {
        if (c.name == "e1" || c.name == "e2") continue;  // mapped to init.x1/x2 by the model
        for (double v : {c.lo, c.hi}) {
          const sim::Scenario s = montecarlo::apply_overrides(base, {c.name}, {v});
          fuzz::check_scenario(s);
        }
      }
    });
  }
  return 0;
}
