// The fixed-step driver: explicit Euler or the classical RK4 at h = Ts on the coupled state
// (x1, x2, d_hat[, z]); the trigger is checked at every step t_k = k Ts, and the metrics are
// recorded every round(output_dt / Ts) steps and at the last one.
#include <algorithm>
#include <cmath>
#include <vector>

#include "src/sim/control_loop.hpp"
#include "src/sim/sample_grid.hpp"
#include "src/solvers/fixed_step.hpp"

namespace ftaudit::sim {

bool run_fixed_step(ControlLoop& loop, bool record_trajectory, DriverStats& stats) {
  const Scenario& s = loop.scenario();
  ClosedLoopSystem& sys = loop.system();
  const int n = sys.full_n();
  const double Ts = s.sim.Ts, t_end = s.sim.t_end;
  const long N = last_grid_index(Ts, t_end);
  const long stride = std::max(1L, std::lround(s.sim.output_dt / Ts));
  std::vector<double> y(n);
  y[0] = s.init.x1;
  y[1] = s.init.x2;
  y[2] = s.init.dhat;
  if (n == 4) y[3] = s.init.x2;
  Point p = sys.point(0.0, y.data());
  if (!loop.fire(0.0, y.data(), p)) {
    loop.observe(p, y.data(), false);
    return false;
  }
  loop.observe(p, y.data(), record_trajectory);
  FixedStepper stepper(s.sim.integrator, static_cast<std::size_t>(n));
  auto f = [&sys](double t, const double* x, double* dx) { sys.rhs(t, x, dx); };
  for (long k = 1; k <= N; ++k) {
    const double t0 = static_cast<double>(k - 1) * Ts, t = static_cast<double>(k) * Ts;
    stepper.step(f, t0, t - t0, y.data());
    ++stats.steps;
    p = sys.point(t, y.data());
    if (!loop.check(t, y.data(), p)) return false;
    const bool at_out = (k % stride == 0) || k == N;
    if (at_out) loop.observe(p, y.data(), record_trajectory);
    if (k < N && (s.trigger.mode == TriggerMode::ttm || p.cond >= 0.0)) {
      if (!at_out) loop.observe(p, y.data(), false);
      if (!loop.fire(t, y.data(), p)) return false;
    }
  }
  return true;
}

}  // namespace ftaudit::sim
