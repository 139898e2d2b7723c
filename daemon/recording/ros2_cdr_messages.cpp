#include "daemon/recording/ros2_cdr_messages.hpp"

#include <cmath>
#include <string>
#include <string_view>

#include "daemon/recording/cdr_writer.hpp"

namespace robostral::recording {
namespace {

// ros2msg writes each type a definition uses after it: a line of '=', "MSG: <type>", its fields.
std::string dependency(std::string_view type, std::string_view fields) {
  std::string text(80, '=');
  text += "\nMSG: ";
  text += type;
  text += '\n';
  text += fields;
  return text;
}

// The fields of geometry_msgs/Twist, which is both a recorded message and a dependency of others.
constexpr std::string_view kTwistFields = "Vector3 linear\nVector3 angular\n";

// What each composite type brings along: its own definition and, depth first, those of its fields.
std::string header_dependencies() {
  return dependency("std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n") +
         dependency("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n");
}

std::string pose_dependencies() {
  return dependency("geometry_msgs/Pose", "Point position\nQuaternion orientation\n") +
         dependency("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n") +
         dependency("geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n");
}

std::string vector3_dependencies() {
  return dependency("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n");
}

std::string twist_dependencies() {
  return dependency("geometry_msgs/Twist", kTwistFields) + vector3_dependencies();
}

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

// Each schema's definition is built once: a MessageSchema only views it.
const MessageSchema& compressed_image_schema() {
  static const std::string definition =
      "std_msgs/Header header\nstring format\nuint8[] data\n" + header_dependencies();
  static const MessageSchema schema{"sensor_msgs/msg/CompressedImage", definition};
  return schema;
}

const MessageSchema& odometry_schema() {
  static const std::string definition =
      "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
      "geometry_msgs/TwistWithCovariance twist\n" +
      header_dependencies() +
      dependency("geometry_msgs/PoseWithCovariance", "Pose pose\nfloat64[36] covariance\n") +
      pose_dependencies() +
      dependency("geometry_msgs/TwistWithCovariance", "Twist twist\nfloat64[36] covariance\n") +
      twist_dependencies();
  static const MessageSchema schema{"nav_msgs/msg/Odometry", definition};
  return schema;
}

const MessageSchema& path_schema() {
  static const std::string definition =
      "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n" + header_dependencies() +
      dependency("geometry_msgs/PoseStamped", "std_msgs/Header header\nPose pose\n") + pose_dependencies();
  static const MessageSchema schema{"nav_msgs/msg/Path", definition};
  return schema;
}

const MessageSchema& twist_schema() {
  static const std::string definition = std::string(kTwistFields) + vector3_dependencies();
  static const MessageSchema schema{"geometry_msgs/msg/Twist", definition};
  return schema;
}

const MessageSchema& twist_stamped_schema() {
  static const std::string definition =
      "std_msgs/Header header\nTwist twist\n" + header_dependencies() + twist_dependencies();
  static const MessageSchema schema{"geometry_msgs/msg/TwistStamped", definition};
  return schema;
}

const MessageSchema& pose_stamped_schema() {
  static const std::string definition =
      "std_msgs/Header header\nPose pose\n" + header_dependencies() + pose_dependencies();
  static const MessageSchema schema{"geometry_msgs/msg/PoseStamped", definition};
  return schema;
}

const MessageSchema& diagnostic_array_schema() {
  static const std::string definition =
      "std_msgs/Header header\nDiagnosticStatus[] status\n" + header_dependencies() +
      dependency("diagnostic_msgs/DiagnosticStatus",
                 "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\n"
                 "byte level\nstring name\nstring message\nstring hardware_id\nKeyValue[] values\n") +
      dependency("diagnostic_msgs/KeyValue", "string key\nstring value\n");
  static const MessageSchema schema{"diagnostic_msgs/msg/DiagnosticArray", definition};
  return schema;
}

const MessageSchema& tf_message_schema() {
  static const std::string definition =
      "geometry_msgs/TransformStamped[] transforms\n" +
      dependency("geometry_msgs/TransformStamped",
                 "std_msgs/Header header\nstring child_frame_id\nTransform transform\n") +
      header_dependencies() +
      dependency("geometry_msgs/Transform", "Vector3 translation\nQuaternion rotation\n") +
      vector3_dependencies() +
      dependency("geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n");
  static const MessageSchema schema{"tf2_msgs/msg/TFMessage", definition};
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

std::vector<std::uint8_t> encode_tf_message(RosTime stamp, std::span<const FrameTransform> transforms) {
  CdrWriter w;
  w.write_sequence_length(transforms.size());
  for (const FrameTransform& t : transforms) {
    write_header(w, stamp, t.parent);
    w.write_string(t.child);
    for (double v : {t.translation.x(), t.translation.y(), t.translation.z()}) w.write(v);
    for (double v : {t.rotation.x(), t.rotation.y(), t.rotation.z(), t.rotation.w()}) w.write(v);
  }
  return w.take();
}

}  // namespace robostral::recording
