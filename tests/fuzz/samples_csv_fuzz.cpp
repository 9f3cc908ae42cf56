// libFuzzer: reading samples.csv (simulate --replay DIR:INDEX, merge). Input: the first line
// is the replay INDEX, the rest a samples.csv text. Checked, in turn:
//   * split_csv_line (src/core/csv.hpp) on every line: as many fields as commas + 1, none
//     holding '\r' or '\n';
//   * montecarlo::read_csv (the merge reader): an accepted table written back by write_csv
//     reads back to the same text;
//   * sim::apply_replay_row (the row part of --replay) over the numerical defaults, then the
//     scenario checks of tests/fuzz/fuzz_common.hpp.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "montecarlo/table.hpp"
#include "src/cli/simulate_cli.hpp"
#include "src/core/csv.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ftaudit;
  if (size > 1 << 16) return 0;
  const std::string text(fuzz::as_text(data, size));
  const auto nl = text.find('\n');
  const std::string index = nl == std::string::npos ? text : text.substr(0, nl);
  const std::string csv = nl == std::string::npos ? std::string() : text.substr(nl + 1);

  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    const auto f = split_csv_line(line);
    if (f.size() != static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1)
      fuzz::fail("split_csv_line: field count");
    for (const auto& x : f)
      if (x.find_first_of("\r\n") != std::string::npos) fuzz::fail("split_csv_line: line break in a field");
  }

  fuzz::run_guarded([&] {
    std::istringstream in(csv);
    const montecarlo::SweepTable t = montecarlo::read_csv(in, "samples.csv");
    std::ostringstream once;
    montecarlo::write_csv(once, t);
    std::istringstream again_in(once.str());
    std::ostringstream twice;
    montecarlo::write_csv(twice, montecarlo::read_csv(again_in, "rewritten"));
    if (once.str() != twice.str()) fuzz::fail("read_csv / write_csv do not round-trip:\n" + once.str());
  });

  if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos) return 0;  // refused by apply_replay
  fuzz::run_guarded([&] {
    std::istringstream in(csv);
    const sim::Scenario s =
        sim::apply_replay_row(in, index, sim::default_scenario(sim::Example::numerical), "fuzz:" + index);
    fuzz::check_scenario(s);
  });
  return 0;
}
