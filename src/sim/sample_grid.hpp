#pragma once
// The sampling grid of a run: t_k = k Ts for k = 0 .. N, N the last index with k Ts <= t_end
// (1e-12 relative and 1e-9 absolute slack in k, so that t_end = 0.3, Ts = 0.1 gives N = 3
// although 0.3 / 0.1 rounds below 3). Instants are indexed, never accumulated.
#include <cmath>

namespace ftaudit::sim {

/// N: the last index of the grid t_k = k step on [0, t_end].
inline long last_grid_index(double step, double t_end) {
  return static_cast<long>(std::floor(t_end / step * (1 + 1e-12) + 1e-9));
}

/// The sampled loop's skeleton: sample(t_k, k == N) at every instant of the grid and
/// advance(t_k, t_{k+1}) between consecutive ones; the first `false` from either ends the run.
template <class Sample, class Advance>
void for_each_sample(double Ts, double t_end, Sample&& sample, Advance&& advance) {
  const long N = last_grid_index(Ts, t_end);
  for (long k = 0; k <= N; ++k) {
    const double t = static_cast<double>(k) * Ts;
    if (!sample(t, k == N) || k == N) return;
    if (!advance(t, static_cast<double>(k + 1) * Ts)) return;
  }
}

}  // namespace ftaudit::sim
