#include "daemon/recording/ros2_cdr_decoders.hpp"

#include <cmath>

#include "daemon/recording/cdr_reader.hpp"

namespace robostral::recording {
namespace {

Timestamp read_time(CdrReader& r) {
  const auto sec = r.read<std::int32_t>();
  const auto nanosec = r.read<std::uint32_t>();
  return static_cast<Timestamp>(sec) * 1'000'000'000 + static_cast<Timestamp>(nanosec);
}

Pose2 read_pose(CdrReader& r) {
  Pose2 pose;
  pose.x = r.read<double>();
  pose.y = r.read<double>();
  (void)r.read<double>();  // z
  (void)r.read<double>();  // qx
  (void)r.read<double>();  // qy
  const double qz = r.read<double>();
  const double qw = r.read<double>();
  pose.theta = 2.0 * std::atan2(qz, qw);
  pose.theta = wrap_angle(pose.theta);
  return pose;
}

Twist2 read_twist(CdrReader& r) {
  Twist2 t;
  t.vx = r.read<double>();
  t.vy = r.read<double>();
  (void)r.read<double>();
  (void)r.read<double>();
  (void)r.read<double>();
  t.wz = r.read<double>();
  return t;
}

void skip_covariance(CdrReader& r) {
  for (int i = 0; i < 36; ++i) (void)r.read<double>();
}

template <typename T>
Result<T> checked(const CdrReader& r, T value, const char* type) {
  if (r.failed())
    return Status(StatusCode::kInvalidArgument, std::string("malformed CDR ") + type + " message");
  return value;
}

}  // namespace

Result<std::string> decode_string(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes);
  std::string text = r.read_string();
  return checked(r, std::move(text), "std_msgs/String");
}

Result<DecodedOdometry> decode_odometry(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes);
  DecodedOdometry out;
  out.stamp = read_time(r);
  out.frame_id = r.read_string();
  out.child_frame_id = r.read_string();
  out.pose = read_pose(r);
  skip_covariance(r);
  out.twist = read_twist(r);
  skip_covariance(r);
  return checked(r, std::move(out), "nav_msgs/Odometry");
}

Result<DecodedTwistStamped> decode_twist_stamped(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes);
  DecodedTwistStamped out;
  out.stamp = read_time(r);
  (void)r.read_string();
  out.twist = read_twist(r);
  return checked(r, out, "geometry_msgs/TwistStamped");
}

Result<DecodedPoseStamped> decode_pose_stamped(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes);
  DecodedPoseStamped out;
  out.stamp = read_time(r);
  out.frame_id = r.read_string();
  out.pose = read_pose(r);
  return checked(r, std::move(out), "geometry_msgs/PoseStamped");
}

Result<DecodedPath> decode_path(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes);
  DecodedPath out;
  out.stamp = read_time(r);
  out.frame_id = r.read_string();
  const std::uint32_t count = r.read_sequence_length();
  // Each PoseStamped takes at least 64 bytes: a count beyond the buffer is malformed, not a reason
  // to reserve gigabytes.
  if (static_cast<std::size_t>(count) > bytes.size() / 64) {
    return Status(StatusCode::kInvalidArgument, "malformed CDR nav_msgs/Path message: pose count too large");
  }
  for (std::uint32_t i = 0; i < count && !r.failed(); ++i) {
    (void)read_time(r);
    (void)r.read_string();
    out.poses.push_back(read_pose(r));
  }
  return checked(r, std::move(out), "nav_msgs/Path");
}

Result<DecodedCompressedImage> decode_compressed_image(std::span<const std::uint8_t> bytes) {
  CdrReader r(bytes);
  DecodedCompressedImage out;
  out.stamp = read_time(r);
  out.frame_id = r.read_string();
  out.format = r.read_string();
  out.data = r.read_bytes();
  return checked(r, std::move(out), "sensor_msgs/CompressedImage");
}

}  // namespace robostral::recording
