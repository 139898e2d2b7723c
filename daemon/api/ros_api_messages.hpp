// The API's outgoing ROS 2 messages built from the project's types. Cyclone's C structs point at
// strings and arrays they do not own, so each builder that needs storage is a small class owning it
// for as long as the message is written. io thread only (they allocate).
#pragma once

#include <string>
#include <vector>

#include "core/action_chunk.hpp"
#include "core/frame_transform.hpp"
#include "core/se2.hpp"
#include "daemon/api/diagnostics.hpp"
#include "drivers/dds/dds_messages.hpp"

namespace robostral::api {

dds::msg::PoseStamped pose_stamped(const Pose2& pose, const dds::msg::Time& stamp, const std::string& frame);

// nav_msgs/Odometry: pose in `odom_frame`, twist in `base_frame` (REP-105).
dds::msg::Odometry odometry(const Pose2& pose, const Twist2& twist, const dds::msg::Time& stamp,
                            const std::string& odom_frame, const std::string& base_frame);

// nav_msgs/Path of a chunk in the odometry frame: origin ∘ pose[i], stamped t0 + (i+1)·dt on the
// wall clock (t0 given as wall time).
class PathMessage {
 public:
  PathMessage(const ActionChunk& chunk, const Pose2& origin, std::int64_t t0_wall_ns,
              const std::string& frame);
  const dds::msg::Path& message() const { return path_; }
  PathMessage(const PathMessage&) = delete;
  PathMessage& operator=(const PathMessage&) = delete;

 private:
  std::string frame_;
  std::vector<dds::msg::PoseStamped> poses_;
  dds::msg::Path path_{};
};

// tf2_msgs/TFMessage: the transforms, all stamped `stamp`.
class TfMessage {
 public:
  TfMessage(std::vector<FrameTransform> transforms, const dds::msg::Time& stamp);
  const dds::msg::TFMessage& message() const { return message_; }
  TfMessage(const TfMessage&) = delete;
  TfMessage& operator=(const TfMessage&) = delete;

 private:
  std::vector<FrameTransform> transforms_;
  std::vector<dds::msg::TransformStamped> stamped_;
  dds::msg::TFMessage message_{};
};

class DiagnosticArrayMessage {
 public:
  explicit DiagnosticArrayMessage(DiagnosticsReport report);
  const dds::msg::DiagnosticArray& message() const { return array_; }
  DiagnosticArrayMessage(const DiagnosticArrayMessage&) = delete;
  DiagnosticArrayMessage& operator=(const DiagnosticArrayMessage&) = delete;

 private:
  DiagnosticsReport report_;
  std::string frame_;
  std::vector<std::vector<dds::msg::KeyValue>> values_;
  std::vector<dds::msg::DiagnosticStatus> status_;
  dds::msg::DiagnosticArray array_{};
};

// Back from the wire (robostral-nav top, tests).
DiagnosticsReport from_message(const dds::msg::DiagnosticArray& array);

}  // namespace robostral::api
