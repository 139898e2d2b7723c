// The ROS 2 messages a recording holds, encoded as CDR straight from the runtime's own types, each
// with its `ros2msg` schema (the text Foxglove and ros2 bag use to decode it).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base_state.hpp"
#include "core/frame_transform.hpp"
#include "core/se2.hpp"

namespace robostral::recording {

// A ROS time: wall-clock seconds and nanoseconds.
struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  static RosTime from_nanos(std::int64_t wall_ns);
};

struct MessageSchema {
  std::string_view name;        // "sensor_msgs/msg/CompressedImage"
  std::string_view definition;  // ros2msg text with its dependencies
};

struct DiagnosticEntry {
  std::uint8_t level = 0;  // 0 OK, 1 WARN, 2 ERROR, 3 STALE
  std::string name;
  std::string message;
  std::vector<std::pair<std::string, std::string>> values;
};

const MessageSchema& string_schema();
const MessageSchema& compressed_image_schema();
const MessageSchema& odometry_schema();
const MessageSchema& path_schema();
const MessageSchema& twist_schema();
const MessageSchema& twist_stamped_schema();
const MessageSchema& pose_stamped_schema();
const MessageSchema& diagnostic_array_schema();
const MessageSchema& tf_message_schema();

std::vector<std::uint8_t> encode_string(std::string_view text);
std::vector<std::uint8_t> encode_compressed_image(RosTime stamp, std::string_view frame_id,
                                                  std::string_view format,
                                                  std::span<const std::uint8_t> data);
std::vector<std::uint8_t> encode_odometry(RosTime stamp, std::string_view frame_id,
                                          std::string_view child_frame_id, const BaseState& state);
std::vector<std::uint8_t> encode_path(RosTime stamp, std::string_view frame_id, std::span<const Pose2> poses);
std::vector<std::uint8_t> encode_twist(const Twist2& twist);
std::vector<std::uint8_t> encode_twist_stamped(RosTime stamp, std::string_view frame_id, const Twist2& twist);
std::vector<std::uint8_t> encode_pose_stamped(RosTime stamp, std::string_view frame_id, const Pose2& pose);
std::vector<std::uint8_t> encode_diagnostic_array(RosTime stamp, std::span<const DiagnosticEntry> entries);
// tf2_msgs/TFMessage: every transform stamped `stamp`.
std::vector<std::uint8_t> encode_tf_message(RosTime stamp, std::span<const FrameTransform> transforms);

}  // namespace robostral::recording
