#include "montecarlo/zeno.hpp"

#include <algorithm>

namespace ftaudit::montecarlo {

ZenoReport detect_zeno(const std::vector<double>& t, const ZenoOptions& opt) {
  ZenoReport rep;
  const std::size_t n = t.size();
  // (a) sliding window: events j..k with t_k - t_j <= window and k - j + 1 > max_events.
  std::size_t j = 0;
  std::size_t geo = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (t[k] - t[j] > opt.window_s) ++j;
    if (k - j + 1 > opt.max_events) {
      rep = {true, t[k], k, "window"};
      return rep;
    }
    // (b) geometric shrinking of tau.
    if (k >= 2) {
      const double a = t[k - 1] - t[k - 2], b = t[k] - t[k - 1];
      if (a > 0 && b <= opt.ratio * a) {
        if (++geo >= opt.run) {
          rep = {true, t[k], k, "geometric"};
          return rep;
        }
      } else {
        geo = 0;
      }
    }
  }
  return rep;
}

std::size_t zeno_row(const std::vector<double>& t, double t_zeno) {
  const auto it = std::upper_bound(t.begin(), t.end(), t_zeno);
  return it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin() - 1);
}

}  // namespace ftaudit::montecarlo
