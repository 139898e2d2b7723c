// The `api` section (and controller.teleop_timeout_s): every key reaches ApiConfig, defaults hold,
// and mistakes are refused with the key path.
#include <gtest/gtest.h>

#include <string>

#include "daemon/config/daemon_config.hpp"

namespace robostral {
namespace {

TEST(ApiSection, DefaultsWhenAbsent) {
  const Result<DaemonConfig> config = parse_config("platform: {type: sim}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_TRUE(config->api.enabled);
  EXPECT_EQ(config->api.max_instruction_bytes, 1000);
  EXPECT_DOUBLE_EQ(config->api.status_rate_hz, 2.0);
  EXPECT_DOUBLE_EQ(config->api.diagnostics_rate_hz, 1.0);
  EXPECT_DOUBLE_EQ(config->controller.teleop_timeout_s, 0.5);
}

TEST(ApiSection, EveryKeyIsRead) {
  const Result<DaemonConfig> config = parse_config(
      "api:\n"
      "  enabled: false\n"
      "  odom_rate_hz: 20\n"
      "  status_rate_hz: 4\n"
      "  diagnostics_rate_hz: 0.5\n"
      "  max_instruction_bytes: 200\n"
      "  command_rate_hz: 2\n"
      "  command_burst: 3\n"
      "  teleop_rate_hz: 30\n"
      "  odom_frame: odom_wheels\n"
      "  base_frame: base_footprint\n"
      "controller: {teleop_timeout_s: 0.3}\n",
      "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  const ApiConfig& api = config->api;
  EXPECT_FALSE(api.enabled);
  EXPECT_DOUBLE_EQ(api.odom_rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(api.status_rate_hz, 4.0);
  EXPECT_DOUBLE_EQ(api.diagnostics_rate_hz, 0.5);
  EXPECT_EQ(api.max_instruction_bytes, 200);
  EXPECT_DOUBLE_EQ(api.command_rate_hz, 2.0);
  EXPECT_EQ(api.command_burst, 3);
  EXPECT_DOUBLE_EQ(api.teleop_rate_hz, 30.0);
  EXPECT_EQ(api.odom_frame, "odom_wheels");
  EXPECT_EQ(api.base_frame, "base_footprint");
  EXPECT_DOUBLE_EQ(config->controller.teleop_timeout_s, 0.3);
}

TEST(ApiSection, MistakesNameTheKey) {
  Result<DaemonConfig> config = parse_config("api: {max_instruction_bytes: 0}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("api.max_instruction_bytes"), std::string::npos)
      << config.status().message();
  config = parse_config("api: {status_hz: 2}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("api.status_hz"), std::string::npos) << config.status().message();
  config = parse_config("api: {odom_frame: \"\"}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("api.odom_frame"), std::string::npos) << config.status().message();
}

}  // namespace
}  // namespace robostral
