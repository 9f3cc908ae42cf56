#pragma once
// The largest |d_hat_a(t) - d_hat_b(t)| of two observer tracks on 2001 points of [0, t_end]
// (0: the same bits there), for the track and reference-cache tests.
#include <algorithm>
#include <cmath>

#include "src/observer/observer_track.hpp"

namespace ftaudit::sim::testing {

inline double worst_gap(const ObserverTrack& a, const ObserverTrack& b, double t_end) {
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = t_end * k / 2000.0;
    worst = std::max(worst, std::fabs(a.dhat(t) - b.dhat(t)));
  }
  return worst;
}

}  // namespace ftaudit::sim::testing
