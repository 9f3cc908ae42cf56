#include "src/scenario/scenario.hpp"

#include "src/core/error.hpp"
#include "src/scenario/enum_tables.hpp"

namespace ftaudit::sim {

std::string to_string(Example e) {
  return name_of(kExamples, e);
}
std::string to_string(Monitor m) {
  return name_of(kMonitors, m);
}
std::string to_string(TriggerMode m) {
  return name_of(kTriggerModes, m);
}
Example parse_example(std::string_view x) {
  if (const auto e = parse_name(kExamples, x)) return *e;
  throw InvalidParameter("example", std::string(x), names_of(kExamples));
}

Scenario default_scenario(Example ex) {
  Scenario s;
  s.example = ex;
  if (ex == Example::robot_arm || ex == Example::motor_arm) s.init.x1 = 0.5;
  if (ex == Example::chain || ex == Example::motor_arm) s.plant.n = 3;
  if (is_order_n(ex)) {
    s.sim.monitor = Monitor::sampled;  // the order-n loop's monitors: sampled, fixed-step
  }
  return s;
}

}  // namespace ftaudit::sim
