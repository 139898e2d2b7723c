// Checks across sections: values that each read fine alone but together describe a robot the daemon
// cannot run safely. Each error names the key to change, with its file and line. Two defaults that
// depend on the platform are resolved here too: where the daemon's odometry would go
// (api.odom_topic), and whether it publishes odom → base_link (api.publish_tf).
#include <array>
#include <iomanip>
#include <sstream>
#include <string>

#include "daemon/config/sections.hpp"
#include "drivers/codecs/hiwonder_rrc_codec.hpp"

namespace robostral::config {
namespace {

constexpr const char* kOdomTopicBesideTheBase = "/robostral/odom";

// A number as people write it: `decimals` places, or as short as it goes when -1.
std::string number(double value, int decimals = -1) {
  std::ostringstream text;
  if (decimals >= 0) text << std::fixed << std::setprecision(decimals);
  text << value;
  return text.str();
}

ConfigNode thread_node(ConfigNode& root, std::string_view thread) {
  return root.child("rt").child("threads").child(thread);
}

void check_rates(ConfigNode& root, const DaemonConfig& config) {
  const double control_period_s = 1.0 / config.rt.control.rate_hz;
  if (config.controller.feedback_timeout_s < 2.0 * control_period_s) {
    thread_node(root, "control")
        .fail("rate_hz", "a period of " + number(control_period_s * 1e3, 1) +
                             " ms leaves controller.feedback_timeout_s (" +
                             number(config.controller.feedback_timeout_s) +
                             " s) less than two ticks: one late tick would fault the robot");
  }
  if (config.rt.policy.rate_hz > config.rt.control.rate_hz) {
    thread_node(root, "policy")
        .fail("rate_hz", number(config.rt.policy.rate_hz) +
                             " Hz is faster than the control loop (rt.threads.control" + ".rate_hz " +
                             number(config.rt.control.rate_hz) + " Hz)");
  }
  if (1.0 / config.rt.policy.rate_hz >= config.policy.horizon_s) {
    thread_node(root, "policy")
        .fail("rate_hz", "a period of " + number(1.0 / config.rt.policy.rate_hz) + " s is not shorter than " +
                             "policy.horizon_s (" + number(config.policy.horizon_s) +
                             " s): every chunk would run out before the next one");
  }
}

// The JetAuto's board takes one motor frame per control tick over the serial line: at a low baud
// rate the frame takes longer than the tick, and the loop can never meet its period.
void check_jetauto_baud(ConfigNode& root, const DaemonConfig& config) {
  if (config.platform.type != "jetauto") return;
  const std::array<rrc::MotorSpeed, 4> motors{{{0, 0.0f}, {1, 0.0f}, {2, 0.0f}, {3, 0.0f}}};
  std::array<std::uint8_t, rrc::kMaxFrame> frame{};
  const double bits = 10.0 * static_cast<double>(rrc::encode_motor_speeds(motors, frame));  // 8N1
  const double frame_s = bits / config.platform.jetauto.baud;
  const double period_s = 1.0 / config.rt.control.rate_hz;
  if (frame_s > period_s) {
    root.child("platform")
        .child("jetauto")
        .fail("baud", "one motor frame takes " + number(frame_s * 1e3, 1) +
                          " ms on the wire, longer than the control period (" + number(period_s * 1e3, 1) +
                          " ms)");
  }
}

// The daemon publishes its odometry on api.odom_topic; a DDS platform reading its feedback from the
// same topic would take the daemon's own estimate for the robot's motion. Left to its default, the
// daemon's odometry moves aside (a ROS 2 base publishes /odom itself); set to the same topic, refused.
void check_odometry_topic(ConfigNode& root, DaemonConfig& config) {
  if (!config.dds.enabled || !config.api.enabled) return;
  const PlatformConfig& p = config.platform;
  std::string feedback;
  std::string key;
  if (p.type == "ros2_cmd_vel") {
    feedback = p.ros2_cmd_vel.odom_topic;
    key = "platform.ros2_cmd_vel.odom_topic";
  } else if (p.type == "galaxea_r1") {
    feedback = p.galaxea_r1.feedback_topic;
    key = "platform.galaxea_r1.feedback_topic";
  } else if (p.type == "unitree_go2") {
    feedback = p.unitree_go2.state_topic;
    key = "platform.unitree_go2.state_topic";
  }
  if (feedback.empty() || feedback != api::namespaced(config.api.ros_namespace, config.api.odom_topic))
    return;
  ConfigNode api = root.child("api");
  if (!api.has("odom_topic")) {
    config.api.odom_topic = kOdomTopicBesideTheBase;
    return;
  }
  api.fail("odom_topic", "'" + feedback + "' is also " + key +
                             ", the robot's feedback: the daemon would read its own odometry as the robot's");
}

// A ROS 2 base's driver publishes odom → base_link itself: two publishers of one transform make tf
// jump between them, so the daemon's is off unless api.publish_tf asks for it.
void resolve_tf_default(ConfigNode& root, DaemonConfig& config) {
  if (config.platform.type == "ros2_cmd_vel" && !root.child("api").has("publish_tf")) {
    config.api.publish_tf = false;
  }
}

}  // namespace

void check_consistency(ConfigNode& root, DaemonConfig& config) {
  check_rates(root, config);
  check_jetauto_baud(root, config);
  check_odometry_topic(root, config);
  resolve_tf_default(root, config);
}

}  // namespace robostral::config
