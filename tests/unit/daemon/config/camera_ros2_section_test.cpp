// The `camera` section's ROS 2 keys: topic, message, max_stamp_age_s, camera_info_timeout_s; the
// Galaxea R1's head camera as the default topic; message auto following image_transport's
// "/compressed" naming; whether the file gives camera.intrinsics (they win over a CameraInfo).
#include <gtest/gtest.h>

#include <string>

#include "daemon/config/daemon_config.hpp"

namespace robostral {
namespace {

TEST(CameraRos2Section, EveryKeyIsRead) {
  const Result<DaemonConfig> config = parse_config(
      "camera:\n"
      "  source: ros2\n"
      "  topic: /front/image\n"
      "  message: compressed\n"
      "  max_stamp_age_s: 0.2\n"
      "  camera_info_timeout_s: 7.5\n",
      "cam.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->camera.topic, "/front/image");
  EXPECT_EQ(config->camera.message, "compressed");
  EXPECT_DOUBLE_EQ(config->camera.max_stamp_age_s, 0.2);
  EXPECT_DOUBLE_EQ(config->camera.camera_info_timeout_s, 7.5);
  EXPECT_FALSE(config->camera.intrinsics_in_file);
}

TEST(CameraRos2Section, IntrinsicsInTheFileAreMarkedAndTheTimeoutIsBounded) {
  const Result<DaemonConfig> config =
      parse_config("camera: {source: ros2, intrinsics: {fx: 400}}\n", "cam.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_TRUE(config->camera.intrinsics_in_file);
  EXPECT_DOUBLE_EQ(config->camera.camera_info_timeout_s, 3.0);

  const Result<DaemonConfig> negative =
      parse_config("camera: {source: ros2, camera_info_timeout_s: -1}\n", "cam.yaml");
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.status().message().find("camera.camera_info_timeout_s"), std::string::npos)
      << negative.status().message();
}

TEST(CameraRos2Section, GalaxeaR1DefaultsToItsHeadCamera) {
  const Result<DaemonConfig> config = parse_config(
      "platform: {type: galaxea_r1}\n"
      "camera: {source: ros2}\n",
      "r1.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->camera.topic, "/hdas/camera_head/left_raw/image_raw_color/compressed");
  EXPECT_EQ(config->camera.message, "compressed");

  // The platform's own key moves the default with it.
  const Result<DaemonConfig> moved = parse_config(
      "platform: {type: galaxea_r1, galaxea_r1: {head_camera_topic: /r1/head/compressed}}\n"
      "camera: {source: ros2}\n",
      "r1.yaml");
  ASSERT_TRUE(moved) << moved.status().message();
  EXPECT_EQ(moved->camera.topic, "/r1/head/compressed");
}

TEST(CameraRos2Section, OtherPlatformsDefaultToTheGenericCompressedTopic) {
  const Result<DaemonConfig> config = parse_config(
      "platform: {type: ros2_cmd_vel}\n"
      "camera: {source: ros2}\n",
      "base.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->camera.topic, kDefaultRos2Topic);
  EXPECT_EQ(config->camera.message, "compressed");
}

TEST(CameraRos2Section, AutoMessageIsRawForAnImageTopic) {
  const Result<DaemonConfig> config =
      parse_config("camera: {source: ros2, topic: /camera/color/image_raw}\n", "cam.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->camera.message, "raw");
}

TEST(CameraRos2Section, BadTopicAndMessageAreLocatedErrors) {
  const Result<DaemonConfig> topic =
      parse_config("camera:\n  source: ros2\n  topic: camera/image\n", "cam.yaml");
  ASSERT_FALSE(topic);
  EXPECT_NE(topic.status().message().find("camera.topic"), std::string::npos) << topic.status().message();
  const Result<DaemonConfig> message = parse_config("camera:\n  source: ros2\n  message: h264\n", "cam.yaml");
  ASSERT_FALSE(message);
  EXPECT_NE(message.status().message().find("camera.message"), std::string::npos)
      << message.status().message();
}

}  // namespace
}  // namespace robostral
