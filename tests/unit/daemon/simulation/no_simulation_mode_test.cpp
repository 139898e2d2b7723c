// A robostral-navd built without the simulator (-DROBOSTRAL_SIMULATOR=OFF, a robot's package) says
// why it cannot simulate, which --check-config reports as a configuration error (exit 2), and
// refuses a simulation with the same reason.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/time.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/simulation/simulation_mode.hpp"

namespace robostral {
namespace {

TEST(NoSimulationMode, SaysWhyItCannotSimulateAndRefusesWithTheSameReason) {
  const std::string reason = simulation_unavailable_reason();
  EXPECT_NE(reason.find("simulation.enabled"), std::string::npos) << reason;
  EXPECT_NE(reason.find("-DROBOSTRAL_SIMULATOR=OFF"), std::string::npos) << reason;

  DaemonConfig config;
  config.simulation.enabled = true;
  const MonotonicClock clock;
  const Result<std::unique_ptr<SimulationMode>> mode = make_simulation_mode(config, clock);
  ASSERT_FALSE(mode);
  EXPECT_EQ(mode.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(mode.status().message(), reason);
}

}  // namespace
}  // namespace robostral
