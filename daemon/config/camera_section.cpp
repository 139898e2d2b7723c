#include <string_view>

#include "daemon/config/camera_geometry_section.hpp"
#include "daemon/config/sections.hpp"

namespace robostral::config {

void read_camera(ConfigNode& node, CameraConfig& out) {
  node.read_one_of("source", out.source, {"sim", "device", "file", "folder", "gstreamer", "ros2"});
  node.read("name", out.name);
  node.read("width", out.width, 16, 8192);
  node.read("height", out.height, 16, 8192);
  node.read("fps", out.fps, 0.1, 1000.0);
  node.read("device", out.device);
  node.read("fourcc", out.fourcc);
  if (!out.fourcc.empty() && out.fourcc.size() != 4)
    node.fail("fourcc", "expected four characters such as MJPG or YUYV, got '" + out.fourcc + "'");
  node.read("pipeline", out.pipeline);
  node.read("path", out.path);
  node.read("loop", out.loop);
  node.read("topic", out.topic);
  if (!out.topic.empty() && (out.topic.size() < 2 || out.topic.front() != '/' || out.topic.back() == '/'))
    node.fail("topic",
              "expected a ROS 2 topic name like /camera/image_raw/compressed, got '" + out.topic + "'");
  node.read_one_of("message", out.message, {"auto", "compressed", "raw"});
  node.read("max_stamp_age_s", out.max_stamp_age_s, 0.0, 60.0);
  node.read("camera_info_timeout_s", out.camera_info_timeout_s, 0.0, 60.0);
  node.read("frozen_timeout_s", out.frozen_timeout_s, 0.0, 3600.0);
  node.read("max_read_failures", out.max_read_failures, 1, 1000);
  node.read("reopen_initial_s", out.reopen_initial_s, 0.01, 600.0);
  node.read("reopen_max_s", out.reopen_max_s, 0.01, 3600.0);
  node.read("store_frames", out.store_frames, 1, 1000);
  out.intrinsics_in_file = node.has("intrinsics");
  read_camera_geometry(node, out.width, out.height, out.geometry);
  if (out.name.empty() || out.name.find('/') != std::string::npos)
    node.fail("name", "expected a non-empty name without '/', got '" + out.name + "'");
  if (out.reopen_max_s < out.reopen_initial_s)
    node.fail("reopen_max_s", "must not be below reopen_initial_s");
  if (out.source == "gstreamer" && out.pipeline.empty())
    node.fail("pipeline", "required when source is gstreamer");
  if ((out.source == "file" || out.source == "folder") && out.path.empty())
    node.fail("path", "required when source is " + out.source);
}

void resolve_camera_topic(const PlatformConfig& platform, CameraConfig& camera) {
  if (camera.source != "ros2") return;
  if (camera.topic.empty()) {
    // The robot's own camera when the platform has one on a topic.
    camera.topic = platform.type == "galaxea_r1" ? platform.galaxea_r1.head_camera_topic : kDefaultRos2Topic;
  }
  if (camera.message == "auto") {
    constexpr std::string_view kCompressedSuffix = "/compressed";
    const bool compressed =
        camera.topic.size() > kCompressedSuffix.size() && camera.topic.ends_with(kCompressedSuffix);
    camera.message = compressed ? "compressed" : "raw";
  }
}

}  // namespace robostral::config
