#include "src/sim/control_loop.hpp"

namespace ftaudit::sim {

bool ControlLoop::fire(double t, const double* y, Point& p) {
  for (;;) {
    if (!check(t, y, p)) return false;
    sys_.hold(p.varpi);
    if (const auto stop = updates_.add(t, sys_.u())) {
      failure_.fail(RunStatus::zeno_guard, *stop, t, y, sys_.full_n());
      return false;
    }
    p = sys_.point(t, y);
    // Sampled/fixed-step monitoring checks again only at the next sample.
    if (!sys_.event_roots() || s_.sim.monitor != Monitor::continuous || !(p.cond >= 0.0)) return true;
  }
}

}  // namespace ftaudit::sim
