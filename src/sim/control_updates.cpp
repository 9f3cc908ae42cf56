#include "src/sim/control_updates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/core/stats.hpp"

namespace ftaudit::sim {

std::optional<std::string> ControlUpdates::add(double t, double u) {
  max_abs_u_ = std::max(max_abs_u_, std::fabs(u));
  const std::size_t k = t_.size();
  t_.push_back(t);
  if (events_) {
    Event e{t, u, std::nullopt};
    if (k > 0) e.inter_event_s = t - t_[k - 1];
    events_->push_back(e);
  }
  const auto M = static_cast<std::size_t>(sim_.zeno_max_events);
  if (k >= M && t - t_[k - M] < sim_.zeno_window) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "Zeno guard: %zu events within %g s (last at t = %.17g)", M + 1, sim_.zeno_window,
                  t);
    return std::string(buf);
  }
  if (static_cast<long>(t_.size()) >= sim_.max_events) return std::string("event budget sim.max_events exhausted");
  return std::nullopt;
}

void ControlUpdates::write_to(Summary& S) const {
  S.events = static_cast<long>(t_.size());
  S.ttm_updates = std::lround(sim_.t_end / sim_.Ts);
  S.saving_percent =
      S.ttm_updates > 0 ? 100.0 * (1.0 - static_cast<double>(S.events) / static_cast<double>(S.ttm_updates)) : 0.0;
  std::vector<double> dts;
  for (std::size_t i = 1; i < t_.size(); ++i) dts.push_back(t_[i] - t_[i - 1]);
  if (!dts.empty()) {
    std::sort(dts.begin(), dts.end());
    S.min_inter_event_s = dts.front();
    S.inter_event_p5_s = percentile_sorted(dts, 0.05);
    S.inter_event_p50_s = percentile_sorted(dts, 0.50);
    S.inter_event_p95_s = percentile_sorted(dts, 0.95);
  }
  S.max_abs_u = max_abs_u_;
}

}  // namespace ftaudit::sim
