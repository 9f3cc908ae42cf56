#pragma once
// Shared by the libFuzzer targets of tests/fuzz (docs/reliability.md).
//
// Contract of every target: InvalidParameter is the accepted way to refuse an input;
// any other exception, a crash, a hang or a sanitizer report is a finding. A scenario
// that validate() accepts must also round-trip through TOML (to_toml, then
// parse_scenario_toml gives equal key_values) and give a JSON with only finite numbers
// (nlohmann dumps NaN / inf as null), and every key its TOML holds is refused as unread, or not,
// after the round trip as before. Violations print the reason and abort().
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "src/core/error.hpp"
#include "src/scenario/keys.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::fuzz {

[[noreturn]] inline void fail(const std::string& why) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", why.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void check_finite_json(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) fail("non-finite number in JSON at " + path);
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) check_finite_json(v, path + "." + k);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite_json(j[i], path + "[" + std::to_string(i) + "]");
  }
}

/// validate(s); if accepted, the TOML round trip and the finite JSON. Returns whether accepted.
inline bool check_scenario(const sim::Scenario& s) {
  try {
    sim::validate(s);
  } catch (const InvalidParameter&) {
    return false;
  }
  const std::string text = sim::to_toml(s);
  sim::Scenario back;
  try {
    back = sim::parse_scenario_toml(text, sim::default_scenario(s.example), "roundtrip");
  } catch (const InvalidParameter& e) {
    fail(std::string("to_toml output refused by parse_scenario_toml: ") + e.what() + "\n" + text);
  }
  const auto a = sim::key_values(s), b = sim::key_values(back);
  if (a != b) {
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
      if (a[i] != b[i]) fail("TOML round trip changed " + a[i].first + ": " + a[i].second + " -> " + b[i].second);
    fail("TOML round trip changed the key list");
  }
  try {
    sim::validate(back);
  } catch (const InvalidParameter& e) {
    fail(std::string("round-tripped scenario refused: ") + e.what());
  }
  check_finite_json(sim::to_json(s), "to_json(s)");
  // The refusal of keys the loop does not read is a property of the values, not of the format:
  // every key the TOML holds (a baseline's own keys only under its design) is refused, or not,
  // before and after the round trip alike.
  const sim::Scenario d = sim::default_scenario(s.example);
  for (const auto& k : sim::detail::keys()) {
    if (!sim::detail::key_applies(k, s)) continue;
    const auto refused = [&](const sim::Scenario& x) {
      return sim::detail::key_text(k, x) != sim::detail::key_text(k, d) && sim::unread_by_the_loop(x, k.name);
    };
    if (refused(s) != refused(back))
      fail(std::string("the unread-key refusal of ") + k.name + " differs across the TOML round trip");
  }
  return true;
}

/// Runs `body`, accepting InvalidParameter as a refusal; any other exception is a finding.
template <class F>
void run_guarded(F&& body) {
  try {
    body();
  } catch (const InvalidParameter&) {
    // the accepted refusal
  } catch (const std::exception& e) {
    fail(std::string("exception other than InvalidParameter: ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    fail("non-std exception");
  }
}

inline std::string_view as_text(const unsigned char* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace ftaudit::fuzz
