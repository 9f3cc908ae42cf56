#pragma once
// The components of a scenario, each built from its own parameter structs: the controller's
// model plant, the simulated (true) plant and the virtual laws (eqs. 32, 55).
#include "src/control/virtual_law.hpp"
#include "src/model/plant.hpp"
#include "src/scenario/scenario.hpp"

namespace ftaudit::sim {

/// What the controller believes: the example's f_i, g_i unscaled.
inline Plant model_plant(const Scenario& s) { return Plant::model(s.example, s.plant, s.disturbance); }
/// The simulated plant: f_i, g_i scaled by plant.*_scale.
inline Plant true_plant(const Scenario& s) { return Plant::truth(s.example, s.plant, s.disturbance); }
/// alpha_1 and u_bar on the model plant.
inline VirtualLaw make_law(const Scenario& s) {
  return VirtualLaw::from(model_plant(s), s.reference, s.barrier, s.control);
}

}  // namespace ftaudit::sim
