// The `recording` section: every key read, and the ranges a user can get wrong.
#include <gtest/gtest.h>

#include <string>

#include "daemon/config/daemon_config.hpp"

namespace robostral {
namespace {

TEST(RecordingSection, EveryKeyIsRead) {
  const Result<DaemonConfig> config = parse_config(
      "recording: {enabled: true, directory: /data/rec, max_file_mb: 64, max_files: 3, camera_rate_hz: 5,"
      " jpeg_quality: 70}\n",
      "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_TRUE(config->recording.enabled);
  EXPECT_EQ(config->recording.directory, "/data/rec");
  EXPECT_DOUBLE_EQ(config->recording.max_file_mb, 64.0);
  EXPECT_EQ(config->recording.max_files, 3);
  EXPECT_DOUBLE_EQ(config->recording.camera_rate_hz, 5.0);
  EXPECT_EQ(config->recording.jpeg_quality, 70);
}

TEST(RecordingSection, DefaultsRecordFramesAtTwoHertz) {
  const Result<DaemonConfig> config = parse_config("", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_FALSE(config->recording.enabled);
  EXPECT_DOUBLE_EQ(config->recording.camera_rate_hz, 2.0);
  EXPECT_EQ(config->recording.jpeg_quality, 80);
}

TEST(RecordingSection, OutOfRangeSaysTheKeyAndTheRange) {
  const Result<DaemonConfig> config = parse_config("recording: {jpeg_quality: 0}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("recording.jpeg_quality"), std::string::npos)
      << config.status().message();
  EXPECT_NE(config.status().message().find("[1, 100]"), std::string::npos) << config.status().message();
}

}  // namespace
}  // namespace robostral
