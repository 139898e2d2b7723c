// The configuration a recording carries (/robostral/config, std_msgs/String JSON, at the start of
// every file) so that `robostral-nav replay` re-runs the answers under the same settings: the
// planner's output format and bounds, the camera geometry, the policy, the controller, the thread
// rates and the platform's kinematics and capabilities. Secrets and addresses (the API key's
// source, the server URL, device paths) are left out.
#pragma once

#include <cstdint>
#include <string>

#include "controllers/platform_interface.hpp"
#include "core/status.hpp"
#include "daemon/config/daemon_config.hpp"

namespace robostral::recording {

struct RecordedConfig {
  DaemonConfig config;  // the recorded sections; the others keep their defaults
  PlatformCapabilities capabilities;
  std::string format = "robostral-recording-config/1";
  // Header stamps and log times are the runtime's (monotonic) times plus this: replay subtracts it.
  // 0 in recordings made before stamps were wall-clock time.
  std::int64_t wall_minus_monotonic_ns = 0;
};

std::string recorded_config_json(const DaemonConfig& config, const PlatformCapabilities& capabilities,
                                 std::int64_t wall_minus_monotonic_ns);
Result<RecordedConfig> parse_recorded_config(const std::string& text);

}  // namespace robostral::recording
