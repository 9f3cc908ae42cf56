// libFuzzer: the interval inputs of `ftaudit bounds --set key=value|key=[lo,hi]`
// (lemmas::bounds::make_inputs). Input: the first line names the example ("robot-arm",
// anything else the numerical one), every further line is one --set, split by
// split_key_value as bounds_cli.cpp does. An accepted input must give, for every key that
// takes an interval and every bounds-only key, an enclosure with lower <= upper and no NaN,
// and its point scenario passes the scenario checks of tests/fuzz/fuzz_common.hpp; the rule of
// the keys the bounds read (why_bounds_unread) answers for every given key without failing.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "lemmas/bounds/bound_inputs.hpp"
#include "src/core/text.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  namespace lb = ftaudit::lemmas::bounds;
  if (size > 4096) return 0;
  std::istringstream in{std::string(fuzz::as_text(data, size))};
  std::string first;
  std::getline(in, first);
  const auto ex = first == "robot-arm" ? sim::Example::robot_arm : sim::Example::numerical;
  std::vector<std::pair<std::string, std::string>> sets;
  for (std::string line; std::getline(in, line) && sets.size() < 16;) {
    auto kv = split_key_value(line);
    if (!kv) return 0;  // refused by the CLI before make_inputs
    sets.push_back(std::move(*kv));
  }
  fuzz::run_guarded([&] {
    const lb::BoundInputs bi = lb::make_inputs(ex, sets);
    auto check = [&](const std::string& key) {
      const auto x = lb::param(bi, key);
      if (std::isnan(x.lower()) || std::isnan(x.upper()) || !(x.lower() <= x.upper()))
        fuzz::fail("bad enclosure of " + key);
    };
    for (const auto& key : lb::interval_keys()) check(key);
    for (const auto& [key, x] : bi.intervals) check(key);
    (void)lb::gn_max(bi);
    (void)lb::trigger_h_bound(bi);
    if (!fuzz::check_scenario(bi.scenario)) fuzz::fail("make_inputs accepted a scenario validate() refuses");
    // The rule of the keys the bounds read answers for every given key, at every order and output.
    for (const auto& kv : sets)
      for (const int n : {lb::kMinBoundsOrder, 3, 6, lb::kMaxBoundsOrder})
        for (const auto what : {lb::BoundsOutput::report, lb::BoundsOutput::n_table, lb::BoundsOutput::closed_loop}) {
          lb::BoundInputs at = bi;
          at.n = n;
          (void)lb::why_bounds_unread(at, what, kv.first);
        }
  });
  return 0;
}
