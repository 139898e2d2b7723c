#include "daemon/recording/ros2_cdr_messages.hpp"

#include <cmath>

#include "daemon/recording/cdr_writer.hpp"

namespace robostral::recording {
namespace {

#define ROS2_SEPARATOR "================================================================================\n"
#define ROS2_TIME ROS2_SEPARATOR "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
#define ROS2_HEADER \
  ROS2_SEPARATOR "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n" ROS2_TIME
#define ROS2_POSE                                                                                   \
  ROS2_SEPARATOR "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n" ROS2_SEPARATOR \
                 "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n" ROS2_SEPARATOR       \
                 "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
#define ROS2_VECTOR3 ROS2_SEPARATOR "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"

void write_time(CdrWriter& w, RosTime t) {
  w.write(t.sec);
  w.write(t.nanosec);
}

void write_header(CdrWriter& w, RosTime stamp, std::string_view frame_id) {
  write_time(w, stamp);
  w.write_string(frame_id);
}

// A planar pose as geometry_msgs/Pose: z = 0, yaw as a quaternion about z.
void write_pose(CdrWriter& w, const Pose2& p) {
  w.write(p.x);
  w.write(p.y);
  w.write(0.0);
  w.write(0.0);
  w.write(0.0);
  w.write(std::sin(p.theta / 2.0));
  w.write(std::cos(p.theta / 2.0));
}

void write_twist(CdrWriter& w, const Twist2& t) {
  for (double v : {t.vx, t.vy, 0.0, 0.0, 0.0, t.wz}) w.write(v);
}

void write_covariance(CdrWriter& w) {
  for (int i = 0; i < 36; ++i) w.write(0.0);
}

}  // namespace

RosTime RosTime::from_nanos(std::int64_t wall_ns) {
  return {static_cast<std::int32_t>(wall_ns / 1'000'000'000),
          static_cast<std::uint32_t>(wall_ns % 1'000'000'000)};
}

const MessageSchema& string_schema() {
  static const MessageSchema schema{"std_msgs/msg/String", "string data\n"};
  return schema;
}

const MessageSchema& compressed_image_schema() {
  static const MessageSchema schema{"sensor_msgs/msg/CompressedImage",
                                    "std_msgs/Header header\nstring format\nuint8[] data\n" ROS2_HEADER};
  return schema;
}

const MessageSchema& odometry_schema() {
  static const MessageSchema schema{
      "nav_msgs/msg/Odometry",
      "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
      "geometry_msgs/TwistWithCovariance twist\n" ROS2_HEADER ROS2_SEPARATOR
      "MSG: geometry_msgs/PoseWithCovariance\nPose pose\nfloat64[36] covariance\n" ROS2_POSE ROS2_SEPARATOR
      "MSG: geometry_msgs/TwistWithCovariance\nTwist twist\nfloat64[36] covariance\n" ROS2_SEPARATOR
      "MSG: geometry_msgs/Twist\nVector3 linear\nVector3 angular\n" ROS2_VECTOR3};
  return schema;
}

const MessageSchema& path_schema() {
  static const MessageSchema schema{
      "nav_msgs/msg/Path",
      "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n" ROS2_HEADER ROS2_SEPARATOR
      "MSG: geometry_msgs/PoseStamped\nstd_msgs/Header header\nPose pose\n" ROS2_POSE};
  return schema;
}

const MessageSchema& twist_schema() {
  static const MessageSchema schema{"geometry_msgs/msg/Twist",
                                    "Vector3 linear\nVector3 angular\n" ROS2_VECTOR3};
  return schema;
}

const MessageSchema& twist_stamped_schema() {
  static const MessageSchema schema{
      "geometry_msgs/msg/TwistStamped",
      "std_msgs/Header header\nTwist twist\n" ROS2_HEADER ROS2_SEPARATOR
      "MSG: geometry_msgs/Twist\nVector3 linear\nVector3 angular\n" ROS2_VECTOR3};
  return schema;
}

const MessageSchema& pose_stamped_schema() {
  static const MessageSchema schema{"geometry_msgs/msg/PoseStamped",
                                    "std_msgs/Header header\nPose pose\n" ROS2_HEADER ROS2_POSE};
  return schema;
}

const MessageSchema& diagnostic_array_schema() {
  static const MessageSchema schema{
      "diagnostic_msgs/msg/DiagnosticArray",
      "std_msgs/Header header\nDiagnosticStatus[] status\n" ROS2_HEADER ROS2_SEPARATOR
      "MSG: diagnostic_msgs/DiagnosticStatus\nbyte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\n"
      "byte level\nstring name\nstring message\nstring hardware_id\nKeyValue[] values\n" ROS2_SEPARATOR
      "MSG: diagnostic_msgs/KeyValue\nstring key\nstring value\n"};
  return schema;
}

std::vector<std::uint8_t> encode_string(std::string_view text) {
  CdrWriter w;
  w.write_string(text);
  return w.take();
}

std::vector<std::uint8_t> encode_compressed_image(RosTime stamp, std::string_view frame_id,
                                                  std::string_view format,
                                                  std::span<const std::uint8_t> data) {
  CdrWriter w;
  write_header(w, stamp, frame_id);
  w.write_string(format);
  w.write_bytes(data.data(), data.size());
  return w.take();
}

std::vector<std::uint8_t> encode_odometry(RosTime stamp, std::string_view frame_id,
                                          std::string_view child_frame_id, const BaseState& state) {
  CdrWriter w;
  write_header(w, stamp, frame_id);
  w.write_string(child_frame_id);
  write_pose(w, state.pose);
  write_covariance(w);
  write_twist(w, state.twist);
  write_covariance(w);
  return w.take();
}

std::vector<std::uint8_t> encode_path(RosTime stamp, std::string_view frame_id,
                                      std::span<const Pose2> poses) {
  CdrWriter w;
  write_header(w, stamp, frame_id);
  w.write_sequence_length(poses.size());
  for (const Pose2& pose : poses) {
    write_header(w, stamp, frame_id);
    write_pose(w, pose);
  }
  return w.take();
}

std::vector<std::uint8_t> encode_twist(const Twist2& twist) {
  CdrWriter w;
  write_twist(w, twist);
  return w.take();
}

std::vector<std::uint8_t> encode_twist_stamped(RosTime stamp, std::string_view frame_id,
                                               const Twist2& twist) {
  CdrWriter w;
  write_header(w, stamp, frame_id);
  write_twist(w, twist);
  return w.take();
}

std::vector<std::uint8_t> encode_pose_stamped(RosTime stamp, std::string_view frame_id, const Pose2& pose) {
  CdrWriter w;
  write_header(w, stamp, frame_id);
  write_pose(w, pose);
  return w.take();
}

std::vector<std::uint8_t> encode_diagnostic_array(RosTime stamp, std::span<const DiagnosticEntry> entries) {
  CdrWriter w;
  write_header(w, stamp, "");
  w.write_sequence_length(entries.size());
  for (const DiagnosticEntry& entry : entries) {
    w.write(entry.level);
    w.write_string(entry.name);
    w.write_string(entry.message);
    w.write_string("robostral-navd");
    w.write_sequence_length(entry.values.size());
    for (const auto& [key, value] : entry.values) {
      w.write_string(key);
      w.write_string(value);
    }
  }
  return w.take();
}

}  // namespace robostral::recording
