// Decoders for the ROS 2 messages `robostral-nav replay` reads back from a recording, the inverse
// of ros2_cdr_messages.hpp for the fields the runtime writes (planar poses: yaw from the
// quaternion about z). Each returns an error naming the message type when the bytes do not decode.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/base_state.hpp"
#include "core/se2.hpp"
#include "core/status.hpp"
#include "core/time.hpp"

namespace robostral::recording {

struct DecodedOdometry {
  Timestamp stamp = 0;
  std::string frame_id;
  std::string child_frame_id;
  Pose2 pose;
  Twist2 twist;
};

struct DecodedTwistStamped {
  Timestamp stamp = 0;
  Twist2 twist;
};

struct DecodedPoseStamped {
  Timestamp stamp = 0;
  std::string frame_id;
  Pose2 pose;
};

struct DecodedPath {
  Timestamp stamp = 0;
  std::string frame_id;
  std::vector<Pose2> poses;
};

struct DecodedCompressedImage {
  Timestamp stamp = 0;
  std::string frame_id;
  std::string format;
  std::vector<std::uint8_t> data;
};

Result<std::string> decode_string(std::span<const std::uint8_t> bytes);
Result<DecodedOdometry> decode_odometry(std::span<const std::uint8_t> bytes);
Result<DecodedTwistStamped> decode_twist_stamped(std::span<const std::uint8_t> bytes);
Result<DecodedPoseStamped> decode_pose_stamped(std::span<const std::uint8_t> bytes);
Result<DecodedPath> decode_path(std::span<const std::uint8_t> bytes);
Result<DecodedCompressedImage> decode_compressed_image(std::span<const std::uint8_t> bytes);

}  // namespace robostral::recording
