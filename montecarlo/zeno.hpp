#pragma once
// Zeno-like accumulation of event times (Remark 1, Theorem 2 part 2).
//
// Given the event instants t_0 < t_1 < ... of one run, with inter-event times
// tau_k = t_{k+1} - t_k, the run is flagged when either
//   (a) some window [t, t + window_s] holds more than max_events events, or
//   (b) the inter-event times shrink geometrically: `run` consecutive ratios
//       tau_{k+1} / tau_k <= ratio (so sum tau converges and the events
//       accumulate at a finite time t_inf ~ t_k + tau_k / (1 - ratio)).
// The report gives the first time at which the rule fired and the event index.
// The bound of eq. 70 (h / varpi_bar > 0) says neither can happen for h > 0.
#include <cstddef>
#include <vector>

namespace ftaudit::montecarlo {

struct ZenoOptions {
  double window_s = 1e-3;
  std::size_t max_events = 200;  // the simulator's guard (sim.zeno_*) uses the same default
  double ratio = 0.8;
  std::size_t run = 30;  // 0.8^30 ~ 1e-3: three decades of geometric shrinking
};

struct ZenoReport {
  bool detected = false;
  double t = 0.0;         ///< first instant at which a rule fired
  std::size_t event = 0;  ///< index of that event
  const char* rule = "";  ///< "window" | "geometric"
};

ZenoReport detect_zeno(const std::vector<double>& event_times, const ZenoOptions& opt = {});

/// The row of a trajectory (instants t, increasing, not empty) whose state a Zeno record gives
/// for a detection at `t_zeno`: the last instant at or before it, the first when none is.
std::size_t zeno_row(const std::vector<double>& t, double t_zeno);

}  // namespace ftaudit::montecarlo
