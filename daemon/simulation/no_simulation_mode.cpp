// The seam's other side in a build without the simulator (daemon/simulation/simulation_mode.hpp).
#include "daemon/simulation/simulation_mode.hpp"

namespace robostral {

std::string simulation_unavailable_reason() {
  return "simulation.enabled: this robostral-navd was built without the simulator "
         "(-DROBOSTRAL_SIMULATOR=OFF); set simulation.enabled: false, or use a build with it";
}

Result<std::unique_ptr<SimulationMode>> make_simulation_mode(DaemonConfig& /*config*/,
                                                             const Clock& /*clock*/) {
  return Status(StatusCode::kInvalidArgument, simulation_unavailable_reason());
}

}  // namespace robostral
