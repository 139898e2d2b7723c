// SimulationMode: the daemon's one seam to the simulator. With `simulation.enabled` the daemon runs
// the simulated robot in a simulated world instead of a robot (the demo, the fault and soak tests);
// all it knows of that world is this interface. sim/mode implements make_simulation_mode, which
// robostral-navd links; a build configured with -DROBOSTRAL_SIMULATOR=OFF (a robot's package) links
// daemon/simulation/no_simulation_mode.cpp instead, which refuses, and so carries no simulator code.
#pragma once

#include <memory>
#include <string>

#include "controllers/platform_interface.hpp"
#include "core/status.hpp"
#include "core/time.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/io/io_part.hpp"
#include "daemon/runtime/runtime.hpp"
#include "drivers/camera/camera.hpp"
#include "drivers/dds/dds_participant.hpp"
#include "policy/policy.hpp"

namespace robostral {

// The io thread's side of the simulation: its part, and where instructions go (it first moves the
// robot to the start of the episode an instruction names).
struct SimulationIo {
  std::unique_ptr<IoPart> part;
  InstructionSink instruct;
};

class SimulationMode {
 public:
  virtual ~SimulationMode() = default;

  // What the runtime is built with instead of make_platform and make_camera; once each. The
  // runtime owns them, and must be destroyed before this.
  virtual std::unique_ptr<Platform> take_platform() = 0;
  virtual std::unique_ptr<Camera> take_camera() = 0;
  // The runtime's policy, wrapped so that policy faults can be injected.
  virtual std::unique_ptr<Policy> wrap_policy(std::unique_ptr<Policy> policy) = 0;
  // Once the runtime runs; participant may be null (then no fault topic).
  virtual SimulationIo make_io(Runtime& runtime, dds::Participant* participant) = 0;
};

// Checks that the configuration can be simulated, loads the scene and the episodes, starts the expert
// VLM and points config.planner.url at it. Only with config.simulation.enabled.
Result<std::unique_ptr<SimulationMode>> make_simulation_mode(DaemonConfig& config, const Clock& clock);

// Why this robostral-navd cannot simulate (empty: it can), so that --check-config refuses a
// simulation.enabled it could not start: a configuration error exits 2 before systemd starts it.
std::string simulation_unavailable_reason();

}  // namespace robostral
