#pragma once
// The log of control updates u(t_k) = varpi(t_k) (eq. 47): the update instants, the
// recorded events, max |u|, and the two guards that stop a run: the Zeno guard (more than
// sim.zeno_max_events updates within sim.zeno_window seconds) and the event budget
// sim.max_events.
#include <optional>
#include <string>
#include <vector>

#include "src/model/params.hpp"
#include "src/sim/summary.hpp"

namespace ftaudit::sim {

class ControlUpdates {
 public:
  /// events: where recorded events go (nullptr: none recorded).
  ControlUpdates(const SimParams& sim, std::vector<Event>* events) : sim_(sim), events_(events) {}
  /// Records an update to u at t. A message when a guard stops the run there.
  std::optional<std::string> add(double t, double u);
  long count() const { return static_cast<long>(t_.size()); }
  /// events, ttm_updates, saving_percent, the inter-event statistics and max_abs_u.
  void write_to(Summary& s) const;

 private:
  const SimParams& sim_;
  std::vector<Event>* events_;
  std::vector<double> t_;
  double max_abs_u_ = 0.0;
};

}  // namespace ftaudit::sim
