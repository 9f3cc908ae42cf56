#include "src/scenario/scenario.hpp"

#include "src/core/error.hpp"
#include "src/core/text.hpp"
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

std::vector<std::string> departures(const Scenario& s) {
  std::vector<std::string> d;
  if (s.control.sig_eps > 0.0)
    d.push_back("control.sig_eps = " + format_lossless(s.control.sig_eps) +
                ": every step's v-term |e|^{r(v-1)} is regularised to (e^2 + eps^2)^{r(v-1)/2}, not the paper's "
                "design (docs/reconstruction.md, order n)");
  return d;
}

}  // namespace ftaudit::sim
