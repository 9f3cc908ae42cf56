#pragma once
// The same-run measurements of the bench programs (bench_simulate, bench_order_n): wall time of
// a callable and the median over interleaved rounds, so that every ratio a bench prints is of
// two medians measured in the same process, on the same machine state.
#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace ftaudit::bench {

/// Mean wall time of reps calls of f, in units of Period (std::milli, std::micro).
template <class Period = std::milli>
double wall_time(const std::function<void()>& f, int reps = 1) {
  const auto a = std::chrono::steady_clock::now();
  for (int k = 0; k < reps; ++k) f();
  return std::chrono::duration<double, Period>(std::chrono::steady_clock::now() - a).count() / reps;
}

/// The middle element of the sorted rounds (the upper of the two middle ones for an even count;
/// the benches use an odd number of rounds).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace ftaudit::bench
