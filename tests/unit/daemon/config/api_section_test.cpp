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
      "  camera_frame: head_camera\n"
      "  camera_optical_frame: head_camera_optical\n"
      "  publish_tf: false\n"
      "  publish_tf_static: false\n"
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
  EXPECT_EQ(api.camera_frame, "head_camera");
  EXPECT_EQ(api.camera_optical_frame, "head_camera_optical");
  EXPECT_FALSE(api.publish_tf);
  EXPECT_FALSE(api.publish_tf_static);
  EXPECT_DOUBLE_EQ(config->controller.teleop_timeout_s, 0.3);
}

// REP-105's names by default; a ROS 2 base publishes odom → base_link itself, so the daemon does not.
TEST(ApiSection, TfIsOnExceptBesideARos2BaseUnlessAskedFor) {
  Result<DaemonConfig> config = parse_config("platform: {type: sim}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_TRUE(config->api.publish_tf);
  EXPECT_TRUE(config->api.publish_tf_static);
  EXPECT_EQ(config->api.camera_frame, "camera_link");
  EXPECT_EQ(config->api.camera_optical_frame, "camera_optical_frame");
  const std::string ros2_base = "platform: {type: ros2_cmd_vel}\ndds: {enabled: true}\n";
  config = parse_config(ros2_base, "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_FALSE(config->api.publish_tf);
  EXPECT_TRUE(config->api.publish_tf_static);
  config = parse_config(ros2_base + "api: {publish_tf: true}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_TRUE(config->api.publish_tf);
}

TEST(ApiSection, FrameIdsMustBeDistinctTfNames) {
  Result<DaemonConfig> config = parse_config("api:\n  camera_frame: base_link\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("robot.yaml:2:"), std::string::npos) << config.status().message();
  EXPECT_NE(config.status().message().find("api.camera_frame: 'base_link' is also api.base_frame"),
            std::string::npos)
      << config.status().message();
  config = parse_config("api: {base_frame: /base_link}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("api.base_frame: expected a tf frame id"), std::string::npos)
      << config.status().message();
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

TEST(ApiSection, ANamespaceIsNormalisedOrRefusedWithItsLine) {
  Result<DaemonConfig> config = parse_config("api: {namespace: robot1}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->api.ros_namespace, "/robot1");
  config = parse_config("api: {namespace: /fleet/robot_2/}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->api.ros_namespace, "/fleet/robot_2");
  config = parse_config("platform: {type: sim}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->api.ros_namespace, "");
  for (const char* bad : {"1robot", "robot one", "a//b", "robot-1"}) {
    config = parse_config(std::string("api:\n  namespace: \"") + bad + "\"\n", "robot.yaml");
    ASSERT_FALSE(config) << bad;
    EXPECT_NE(config.status().message().find("robot.yaml:2:"), std::string::npos)
        << config.status().message();
    EXPECT_NE(config.status().message().find("api.namespace: expected a ROS 2 namespace"), std::string::npos)
        << config.status().message();
  }
}

// A ROS 2 base in namespace robot1 publishes /robot1/odom: the daemon's odometry, under the same
// namespace, moves aside as it does without one.
TEST(ApiSection, TheOdometryMovesAsideFromANamespacedBase) {
  const Result<DaemonConfig> config = parse_config(
      "platform: {type: ros2_cmd_vel, ros2_cmd_vel: {odom_topic: /robot1/odom}}\n"
      "dds: {enabled: true}\n"
      "api: {namespace: robot1}\n",
      "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->api.odom_topic, "/robostral/odom");
}

}  // namespace
}  // namespace robostral
