// The summary of a sweep in bounded memory: SummaryAccumulator over N synthetic rows under an
// address-space limit (RLIMIT_AS) of the process's size at start plus a headroom far below
// what keeping the rows' values in memory needs (5 doubles a row: 400 MB at N = 10^7).
// Exit 0 when the summary is complete and counts every row; 3 when memory ran out.
// --twin keeps every value in memory (a spill buffer larger than N), so it must run out
// (CTest WILL_FAIL): the check can fail.
// Usage: summary_memory_check [--rows N] [--headroom-mib M] [--twin]
#include <sys/resource.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>
#include <string>

#include "montecarlo/checks.hpp"

namespace mc = ftaudit::montecarlo;

namespace {
std::uint64_t vm_size_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::uint64_t rows = 10'000'000, headroom_mib = 160;
  bool twin = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--twin")
      twin = true;
    else if (a == "--rows" && k + 1 < argc)
      rows = std::stoull(argv[++k]);
    else if (a == "--headroom-mib" && k + 1 < argc)
      headroom_mib = std::stoull(argv[++k]);
    else {
      std::cerr << "usage: summary_memory_check [--rows N] [--headroom-mib M] [--twin]\n";
      return 2;
    }
  }
  mc::SweepTable head;
  head.coord_names = {"e1", "e2"};
  head.metric_names = {"margin_e1", "margin_e2", "band_1pct_s", "min_inter_event_s", "iet_bound_s"};
  mc::SummaryOptions o;
  o.settle_metric = "band_1pct_s";
  o.continuous_monitoring = true;
  o.spill_dir = ".";
  if (twin) o.spill_buffer = static_cast<std::size_t>(rows) + 1;
  const std::uint64_t limit = vm_size_bytes() + (headroom_mib << 20);
  const rlimit rl{limit, limit};
  if (setrlimit(RLIMIT_AS, &rl) != 0) {
    std::perror("setrlimit");
    return 2;
  }
  try {
    mc::SummaryAccumulator acc(head, o);
    mc::SampleRecord r{0, {}, {0, 0}, {0, 0, 0, 0, 0}, "ok"};
    for (std::uint64_t i = 0; i < rows; ++i) {
      const double x = std::sin(static_cast<double>(i) * 0.001);
      r.index = i;
      r.coords = {x, 0.5 * x};
      r.metrics = {0.9 - std::abs(x), 0.8, 1.0 + x * x, 0.01 + 0.001 * std::abs(x), 0.005};
      acc.add(r);
    }
    const auto s = acc.finish();
    const bool complete = s.at("samples").get<std::uint64_t>() == rows &&
                          s.at("checks").at("inter_event").at("distribution").at("runs").get<std::uint64_t>() == rows;
    std::cout << "rows " << rows << ", limit " << (limit >> 20) << " MiB, median settling "
              << s.at("settling_time_s").at("median") << ", verdict "
              << s.at("checks").at("controller_independence").at("verdict") << "\n";
    return complete ? 0 : 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "out of memory under RLIMIT_AS " << (limit >> 20) << " MiB\n";
    return 3;
  }
}
