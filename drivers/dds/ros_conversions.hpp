// Conversions between the ROS 2 message structs and the project's types: twists, planar poses from
// quaternions, header stamps. Pure functions; no DDS calls.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/se2.hpp"
#include "core/time.hpp"
#include "drivers/dds/dds_messages.hpp"

namespace robostral::dds {

inline msg::Twist to_ros_twist(const Twist2& twist) {
  msg::Twist out{};
  out.linear.x = twist.vx;
  out.linear.y = twist.vy;
  out.angular.z = twist.wz;
  return out;
}

inline Twist2 from_ros_twist(const msg::Twist& twist) {
  return {twist.linear.x, twist.linear.y, twist.angular.z};
}

// Yaw (rotation about z) of a unit quaternion.
inline double yaw_of(double w, double x, double y, double z) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

inline msg::Quaternion quaternion_from_yaw(double yaw) {
  msg::Quaternion q{};
  q.w = std::cos(0.5 * yaw);
  q.z = std::sin(0.5 * yaw);
  return q;
}

inline Pose2 from_ros_pose(const msg::Pose& pose) {
  const auto& q = pose.orientation;
  return {pose.position.x, pose.position.y, yaw_of(q.w, q.x, q.y, q.z)};
}

inline msg::Time to_ros_time(std::int64_t nanoseconds) {
  msg::Time t{};
  t.sec = static_cast<std::int32_t>(nanoseconds / kNanosPerSecond);
  t.nanosec = static_cast<std::uint32_t>(nanoseconds % kNanosPerSecond);
  return t;
}

inline std::int64_t from_ros_time(const msg::Time& t) {
  return static_cast<std::int64_t>(t.sec) * kNanosPerSecond + static_cast<std::int64_t>(t.nanosec);
}

// The wall clock, for ROS headers (docs/architecture.md, "Time and frames": the process runs on
// monotonic time and reads the wall clock only at its edges).
inline msg::Time ros_now() {
  return to_ros_time(wall_clock_now());
}

}  // namespace robostral::dds
