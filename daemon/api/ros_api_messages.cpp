#include "daemon/api/ros_api_messages.hpp"

#include <algorithm>

#include "drivers/dds/ros_conversions.hpp"

namespace robostral::api {
namespace {

// The C structs take char*; Cyclone only reads through them when writing.
char* text(const std::string& s) {
  return const_cast<char*>(s.c_str());
}

std::string from_text(const char* s) {
  return s != nullptr ? std::string(s) : std::string();
}

}  // namespace

dds::msg::PoseStamped pose_stamped(const Pose2& pose, const dds::msg::Time& stamp, const std::string& frame) {
  dds::msg::PoseStamped out{};
  out.header.stamp = stamp;
  out.header.frame_id = text(frame);
  out.pose.position.x = pose.x;
  out.pose.position.y = pose.y;
  out.pose.orientation = dds::quaternion_from_yaw(pose.theta);
  return out;
}

dds::msg::Odometry odometry(const Pose2& pose, const Twist2& twist, const dds::msg::Time& stamp,
                            const std::string& odom_frame, const std::string& base_frame) {
  dds::msg::Odometry out{};
  out.header.stamp = stamp;
  out.header.frame_id = text(odom_frame);
  out.child_frame_id = text(base_frame);
  out.pose.pose.position.x = pose.x;
  out.pose.pose.position.y = pose.y;
  out.pose.pose.orientation = dds::quaternion_from_yaw(pose.theta);
  out.twist.twist = dds::to_ros_twist(twist);
  return out;
}

PathMessage::PathMessage(const ActionChunk& chunk, const Pose2& origin, std::int64_t t0_wall_ns,
                         const std::string& frame)
    : frame_(frame) {
  const std::size_t count = std::min(chunk.count, ActionChunk::kMaxPoses);
  poses_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t t = t0_wall_ns + static_cast<std::int64_t>(i + 1) * chunk.dt;
    poses_.push_back(pose_stamped(origin.compose(chunk.poses[i]), dds::to_ros_time(t), frame_));
  }
  path_.header.stamp = dds::to_ros_time(t0_wall_ns);
  path_.header.frame_id = text(frame_);
  path_.poses._length = static_cast<std::uint32_t>(poses_.size());
  path_.poses._maximum = path_.poses._length;
  path_.poses._buffer = poses_.data();
  path_.poses._release = false;
}

TfMessage::TfMessage(std::vector<FrameTransform> transforms, const dds::msg::Time& stamp)
    : transforms_(std::move(transforms)) {
  stamped_.reserve(transforms_.size());
  for (const FrameTransform& t : transforms_) {
    dds::msg::TransformStamped out{};
    out.header.stamp = stamp;
    out.header.frame_id = text(t.parent);
    out.child_frame_id = text(t.child);
    out.transform.translation.x = t.translation.x();
    out.transform.translation.y = t.translation.y();
    out.transform.translation.z = t.translation.z();
    out.transform.rotation.x = t.rotation.x();
    out.transform.rotation.y = t.rotation.y();
    out.transform.rotation.z = t.rotation.z();
    out.transform.rotation.w = t.rotation.w();
    stamped_.push_back(out);
  }
  message_.transforms._length = static_cast<std::uint32_t>(stamped_.size());
  message_.transforms._maximum = message_.transforms._length;
  message_.transforms._buffer = stamped_.data();
  message_.transforms._release = false;
}

DiagnosticArrayMessage::DiagnosticArrayMessage(DiagnosticsReport report) : report_(std::move(report)) {
  values_.resize(report_.status.size());
  status_.resize(report_.status.size());
  for (std::size_t i = 0; i < report_.status.size(); ++i) {
    const DiagnosticsReport::Status& in = report_.status[i];
    for (const DiagnosticsReport::KeyValue& kv : in.values) {
      dds::msg::KeyValue out{};
      out.key = text(kv.key);
      out.value = text(kv.value);
      values_[i].push_back(out);
    }
    dds::msg::DiagnosticStatus& out = status_[i];
    out = {};
    out.level = in.level;
    out.name = text(in.name);
    out.message = text(in.message);
    out.hardware_id = text(in.hardware_id);
    out.values._length = static_cast<std::uint32_t>(values_[i].size());
    out.values._maximum = out.values._length;
    out.values._buffer = values_[i].data();
    out.values._release = false;
  }
  array_.header.stamp = dds::ros_now();
  array_.header.frame_id = text(frame_);
  array_.status._length = static_cast<std::uint32_t>(status_.size());
  array_.status._maximum = array_.status._length;
  array_.status._buffer = status_.data();
  array_.status._release = false;
}

DiagnosticsReport from_message(const dds::msg::DiagnosticArray& array) {
  DiagnosticsReport report;
  report.stamp = dds::from_ros_time(array.header.stamp);
  for (std::uint32_t i = 0; i < array.status._length; ++i) {
    const dds::msg::DiagnosticStatus& in = array.status._buffer[i];
    DiagnosticsReport::Status out;
    out.level = in.level;
    out.name = from_text(in.name);
    out.message = from_text(in.message);
    out.hardware_id = from_text(in.hardware_id);
    for (std::uint32_t k = 0; k < in.values._length; ++k) {
      out.values.push_back({from_text(in.values._buffer[k].key), from_text(in.values._buffer[k].value)});
    }
    report.status.push_back(std::move(out));
  }
  return report;
}

}  // namespace robostral::api
