#pragma once
// The components of a scenario, each built from its own parameter structs: the controller's
// model plant, the simulated (true) plant and the virtual laws (eqs. 32, 55).
#include "src/control/backstepping_n.hpp"
#include "src/control/virtual_law.hpp"
#include "src/model/plant.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::sim {

/// What the controller believes: the example's f_i, g_i unscaled.
inline Plant model_plant(const Scenario& s) {
  return Plant::model(s.example, s.plant, s.disturbance);
}
/// The simulated plant: f_i, g_i scaled by plant.*_scale.
inline Plant true_plant(const Scenario& s) {
  return Plant::truth(s.example, s.plant, s.disturbance);
}
/// alpha_1 and u_bar on the model plant.
inline VirtualLaw make_law(const Scenario& s) {
  return VirtualLaw::from(model_plant(s), s.reference, s.barrier, s.control);
}

/// The order-n plant (any example) and its laws (src/control/backstepping_n.hpp).
inline OrderNPlant model_plant_n(const Scenario& s) {
  return OrderNPlant::model(s.example, s.plant, s.disturbance);
}
inline OrderNPlant true_plant_n(const Scenario& s) {
  return OrderNPlant::truth(s.example, s.plant, s.disturbance);
}
inline BacksteppingN make_laws_n(const Scenario& s) {
  return BacksteppingN::from(model_plant_n(s), s.reference, s.barrier, s.control);
}
/// x(0) of the order-n loop: init.x1, init.x2, and x_i(0) = alpha_{i-1}(x(0), 0) + init.e_i for
/// i = 3..n (the remaining entries 0).
inline std::array<double, BacksteppingN::kMaxN> initial_state_n(const Scenario& s) {
  std::array<double, BacksteppingN::kMaxN> x{s.init.x1, s.init.x2, 0.0, 0.0, 0.0, 0.0};
  const int n = OrderNPlant::order_of(s.example, s.plant);
  if (n < 3 || n > BacksteppingN::kMaxN) return x;
  const BacksteppingN L = make_laws_n(s);
  for (int i = 3; i <= n; ++i)
    x[static_cast<std::size_t>(i - 1)] = L.alpha(i - 1, 0.0, x.data()) + s.init.e_hi[static_cast<std::size_t>(i - 3)];
  return x;
}

}  // namespace ftaudit::sim
