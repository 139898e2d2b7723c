// The `api` section: the daemon's DDS API (commands in, odometry, tf, plan, waypoint, status and
// diagnostics out) and the limits that protect it from oversize, malformed or flooding commands.
#pragma once

#include <string>

#include "daemon/api/api_topics.hpp"

namespace robostral {

struct ApiConfig {
  bool enabled = true;  // served whenever DDS is enabled (dds.enabled)
  // Every topic of the API under this ROS 2 namespace ("/robot1": /robot1/odom, /robot1/tf, ...), so
  // that several robots share one domain; "" for none. Normalised: a leading '/', none trailing.
  std::string ros_namespace;
  double odom_rate_hz = 0.0;    // /odom rate; 0 publishes on every io step (rt.io.rate_hz)
  double status_rate_hz = 2.0;  // /robostral/status, plus one on every change
  double diagnostics_rate_hz = 1.0;
  int max_instruction_bytes = 1000;  // longer instructions are refused (UTF-8 is checked too)
  // Per command topic (instruction, cancel, estop, teleop): a token bucket refilled at `rate` per
  // second holding at most `burst`; a command finding it empty is rejected and counted.
  double command_rate_hz = 5.0;
  int command_burst = 5;
  double teleop_rate_hz = 50.0;  // teleop streams faster, so it has its own rate (burst 10)
  // The daemon's odometry, under ros_namespace too. Never the topic a DDS platform reads its feedback from
  // (the configuration refuses that): a ROS 2 base that publishes /odom itself needs this moved, e.g.
  // /robostral/odom.
  std::string odom_topic = api::kOdomTopic;
  // Frame ids (REP-103/105): the odometry frame, the base, the camera's body and optical frames.
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string camera_frame = "camera_link";
  std::string camera_optical_frame = "camera_optical_frame";
  // odom → base_frame on /tf at the /odom rate. Off by default on a ros2_cmd_vel base, whose own
  // driver publishes it (tf would have two publishers of one transform).
  bool publish_tf = true;
  // base_frame → camera_frame → camera_optical_frame on /tf_static (from camera.mount).
  bool publish_tf_static = true;
};

}  // namespace robostral
