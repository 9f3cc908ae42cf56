#include "src/scenario/scenario.hpp"

#include "src/core/error.hpp"
#include "src/scenario/components.hpp"
#include "src/scenario/enum_tables.hpp"

namespace ftaudit::sim {

std::string to_string(Example e) { return name_of(kExamples, e); }
std::string to_string(Monitor m) { return name_of(kMonitors, m); }
std::string to_string(TriggerMode m) { return name_of(kTriggerModes, m); }
Example parse_example(std::string_view x) {
  if (const auto e = parse_name(kExamples, x)) return *e;
  throw InvalidParameter("example", std::string(x), names_of(kExamples));
}

void set_order_n_initial_errors(Scenario& s, double e0) {
  const int n = OrderNPlant::order_of(s.example, s.plant);
  for (int i = 3; i <= n; ++i) {
    const BacksteppingN L = make_laws_n(s);
    const auto x0 = initial_state_n(s);
    s.init.x_hi[static_cast<std::size_t>(i - 3)] = L.alpha(i - 1, 0.0, x0.data()) + e0;
  }
}

Scenario default_scenario(Example ex) {
  Scenario s;
  s.example = ex;
  if (ex == Example::robot_arm || ex == Example::motor_arm) s.init.x1 = 0.5;
  if (ex == Example::chain || ex == Example::motor_arm) s.plant.n = 3;
  if (is_order_n(ex)) {
    s.sim.monitor = Monitor::sampled;  // the order-n loop's monitors: sampled, fixed-step
    // x_i(0) = alpha_{i-1}(0) + 0.1 for i >= 3: e_i(0) = 0.1, inside every default barrier
    // (a zero e_i(0) would put the sig-powers' singularity at t = 0).
    set_order_n_initial_errors(s, 0.1);
  }
  return s;
}

}  // namespace ftaudit::sim
