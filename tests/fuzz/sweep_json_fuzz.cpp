// libFuzzer: reading a sweep.json back (merge, sweep --resume; montecarlo/sweep_json.hpp). The
// input is the file's text. Checked:
//   * text that is not JSON is the caller's refusal (parse error), not this reader's;
//   * sweep_config_of, summary_options_of and zeno_options_of refuse anything else with
//     InvalidParameter only (tests/fuzz/fuzz_common.hpp);
//   * a sweep.json sweep_config_of accepts is written back by sweep_json to the same JSON, and
//     its shard is a slice of [0, n).
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "montecarlo/sweep_json.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  if (size > 1 << 16) return 0;
  const nlohmann::json j = nlohmann::json::parse(fuzz::as_text(data, size), nullptr, false);
  if (j.is_discarded()) return 0;
  fuzz::run_guarded([&] {
    const montecarlo::SweepConfig cfg = montecarlo::sweep_config_of(j, "sweep.json");
    if (montecarlo::sweep_json(cfg, j.at("model")) != j)
      fuzz::fail("an accepted sweep.json is not what sweep_json writes back:\n" + j.dump());
    const auto b = cfg.shard.begin(cfg.n), e = cfg.shard.end(cfg.n);
    if (!(b <= e && e <= cfg.n)) fuzz::fail("an accepted shard is not a slice of [0, n):\n" + j.dump());
  });
  fuzz::run_guarded([&] { montecarlo::summary_options_of(j, "sweep.json"); });
  fuzz::run_guarded([&] { montecarlo::zeno_options_of(j, "sweep.json"); });
  return 0;
}
