// A workbench built without physics (GAITTRUST_BUILD_PHYSICS off, or MuJoCo not found): the
// Locomotion readout says so and never runs.
#include "gui/locomotion_simulation.hpp"

namespace gaittrust::gui {

bool locomotion_physics_built() {
  return false;
}

LocomotionResult simulate_locomotion(const LocomotionRequest& request, const std::atomic<bool>&) {
  LocomotionResult out;
  out.id = request.id;
  out.gait = request.gait;
  out.error = "physics not built";
  return out;
}

}  // namespace gaittrust::gui
