// The ROS 2 topic names of the daemon's DDS API, shared by the daemon and robostral-nav, and the
// namespace that puts several robots' APIs on one domain (api.namespace, robostral-nav --namespace).
#pragma once

#include <cctype>
#include <optional>
#include <string>
#include <string_view>

namespace robostral::api {

// Inputs (std_msgs/String, std_msgs/Empty, std_msgs/Bool, geometry_msgs/Twist).
inline constexpr const char* kInstructionTopic = "/robostral/instruction";
inline constexpr const char* kCancelTopic = "/robostral/cancel";
// true engages the e-stop; false is ignored (a stale or stuck publisher must not release it).
inline constexpr const char* kEstopTopic = "/robostral/estop";
// Releases one latch (a fault, then an e-stop): a deliberate act of its own (robostral-nav release).
inline constexpr const char* kEstopReleaseTopic = "/robostral/estop_release";
inline constexpr const char* kTeleopTopic = "/robostral/teleop";
// Outputs (nav_msgs/Odometry, nav_msgs/Path, geometry_msgs/PoseStamped, std_msgs/String JSON,
// diagnostic_msgs/DiagnosticArray).
inline constexpr const char* kOdomTopic = "/odom";
inline constexpr const char* kPlanTopic = "/robostral/plan";
inline constexpr const char* kWaypointTopic = "/robostral/waypoint";
inline constexpr const char* kStatusTopic = "/robostral/status";
inline constexpr const char* kDiagnosticsTopic = "/diagnostics";
// tf2_msgs/TFMessage: odom → base_link at the /odom rate; the camera's mount, transient-local.
inline constexpr const char* kTfTopic = "/tf";
inline constexpr const char* kTfStaticTopic = "/tf_static";

// A namespace as written ("robot1", "/robot1", "/fleet/robot1/"): "/robot1", "" for none, or nothing
// when it is not a ROS 2 name (tokens of letters, digits and '_', none starting with a digit).
inline std::optional<std::string> normalise_namespace(std::string_view text) {
  while (!text.empty() && text.back() == '/') text.remove_suffix(1);
  if (!text.empty() && text.front() == '/') text.remove_prefix(1);
  std::string out;
  bool token_start = true;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '/') {
      if (token_start) return std::nullopt;  // "a//b", "//a"
      token_start = true;
    } else if ((std::isalnum(u) != 0 && (!token_start || std::isdigit(u) == 0)) || c == '_') {
      if (token_start) out += '/';
      token_start = false;
    } else {
      return std::nullopt;
    }
    if (c != '/') out += c;
  }
  return out;
}

// A topic of the API under a normalised namespace: ("/robot1", "/odom") is "/robot1/odom", as a ROS 2
// node in namespace /robot1 names its relative topics (tf included: "/robot1/tf").
inline std::string namespaced(std::string_view ns, std::string_view topic) {
  return std::string(ns) + std::string(topic);
}

}  // namespace robostral::api
