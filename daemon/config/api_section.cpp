#include <iterator>
#include <optional>
#include <string>
#include <utility>

#include "daemon/config/dds_platform_sections.hpp"
#include "daemon/config/sections.hpp"

namespace robostral::config {
namespace {

// A tf frame id: not empty, and without the leading '/' that tf2 refuses.
void read_frame(ConfigNode& node, std::string_view key, std::string& out) {
  node.read(key, out);
  if (out.empty()) node.fail(key, "must not be empty (ROS frame ids name the frame)");
  if (out.front() == '/' || out.find_first_of(" \t\n") != std::string::npos) {
    node.fail(key, "expected a tf frame id like base_link (no leading '/', no spaces), got '" + out + "'");
  }
}

}  // namespace

void read_api(ConfigNode& node, ApiConfig& out) {
  node.read("enabled", out.enabled);
  std::string ns;
  node.read("namespace", ns);
  const std::optional<std::string> normalised = api::normalise_namespace(ns);
  if (!normalised) {
    node.fail("namespace",
              "expected a ROS 2 namespace like robot1 or /fleet/robot1 (letters, digits and '_', "
              "no token starting with a digit), got '" +
                  ns + "'");
  }
  out.ros_namespace = *normalised;
  node.read("odom_rate_hz", out.odom_rate_hz, 0.0, 1000.0);
  node.read("status_rate_hz", out.status_rate_hz, 0.1, 100.0);
  node.read("diagnostics_rate_hz", out.diagnostics_rate_hz, 0.1, 100.0);
  node.read("max_instruction_bytes", out.max_instruction_bytes, 1, 1'000'000);
  node.read("command_rate_hz", out.command_rate_hz, 0.01, 1000.0);
  node.read("command_burst", out.command_burst, 1, 1000);
  node.read("teleop_rate_hz", out.teleop_rate_hz, 1.0, 1000.0);
  read_topic(node, "odom_topic", out.odom_topic);
  read_frame(node, "odom_frame", out.odom_frame);
  read_frame(node, "base_frame", out.base_frame);
  read_frame(node, "camera_frame", out.camera_frame);
  read_frame(node, "camera_optical_frame", out.camera_optical_frame);
  const std::pair<const char*, const std::string*> frames[] = {
      {"odom_frame", &out.odom_frame},
      {"base_frame", &out.base_frame},
      {"camera_frame", &out.camera_frame},
      {"camera_optical_frame", &out.camera_optical_frame}};
  for (std::size_t i = 0; i < std::size(frames); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (*frames[i].second != *frames[j].second) continue;
      // At the key the file sets (the other may be a default).
      const bool at_i = node.has(frames[i].first);
      node.fail(at_i ? frames[i].first : frames[j].first, "'" + *frames[i].second + "' is also api." +
                                                              (at_i ? frames[j].first : frames[i].first) +
                                                              ": tf needs a name per frame");
    }
  }
  node.read("publish_tf", out.publish_tf);
  node.read("publish_tf_static", out.publish_tf_static);
}

}  // namespace robostral::config
