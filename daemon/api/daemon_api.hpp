// DaemonApi: the daemon's DDS API, an IoPart on the io thread (docs/architecture.md). It takes the
// commands (/robostral/instruction, /cancel, /estop, /estop_release, /teleop), checks each one (size,
// encoding, finite values, a per-topic rate limit; every reject counted by reason and logged rate-limited)
// and hands it to the runtime; it publishes /odom, /tf, /tf_static, /robostral/plan, /robostral/waypoint,
// /robostral/status and /diagnostics from the runtime's snapshot and the control telemetry.
// /tf carries odom → base_link with each /odom (api.publish_tf); /tf_static base_link → camera_link →
// the optical frame from camera.mount once, transient-local as tf2_ros's static broadcaster, so a
// tool started later gets it too (api.publish_tf_static). With api.namespace every topic is under it
// (/robot1/odom, /robot1/tf, ...), so several robots share one domain.
//
// Commands are read with ROS 2's default (reliable) QoS so a one-shot message from robostral-nav is
// not lost; teleop with the sensor-data profile (best effort), which matches any joystick node.
// An e-stop (true) is never rate limited: only a release is. false on /robostral/estop is ignored
// (counted, logged once): releasing is a separate, deliberate message on /robostral/estop_release.
// /robostral/waypoint is a geometry_msgs/PoseStamped: the target in the odometry frame (the
// waypoint's displacement applied to the odometry pose at the context frame's time), which RViz and
// Nav2 tools show as they are.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/pose_history.hpp"
#include "daemon/api/api_config.hpp"
#include "daemon/api/command_checks.hpp"
#include "daemon/api/diagnostics.hpp"
#include "daemon/api/status_report.hpp"
#include "daemon/io/io_part.hpp"
#include "daemon/runtime/runtime.hpp"
#include "daemon/service/rate_limited_log.hpp"
#include "drivers/dds/dds_endpoint.hpp"

namespace robostral {

class DaemonApi final : public IoPart {
 public:
  // Creates the readers and writers and registers a telemetry observer on `runtime` (so call it
  // before the io thread starts). `instruct` receives each instruction that passed the checks.
  // `hardware_id` names the robot in /diagnostics (platform.name).
  static Result<std::unique_ptr<DaemonApi>> create(const ApiConfig& config, Runtime& runtime,
                                                   dds::Participant& participant, InstructionSink instruct,
                                                   std::string hardware_id);

  void step(Timestamp now) override;
  std::vector<dds_entity_t> readers() const override;

  const api::RejectCounters& rejects() const { return rejects_; }
  const api::CommandCounts& commands() const { return commands_; }
  // The last diagnostics published (for a recorder in the same io thread).
  const api::DiagnosticsReport& last_diagnostics() const { return last_diagnostics_; }

 private:
  // What the telemetry observer collects; shared with the observer so it never dangles.
  struct Observed {
    api::DiagnosticsCollector diagnostics;
    PoseHistory<1024> poses;  // 10 s of odometry at 100 Hz, to place a waypoint in the odom frame
  };

  DaemonApi(const ApiConfig& config, Runtime& runtime, InstructionSink instruct, std::string hardware_id);

  void take_commands(Timestamp now);
  void on_instruction(Timestamp now, const char* data);
  void on_estop(Timestamp now, bool engage);
  void on_release(Timestamp now);
  bool reject(Timestamp now, api::RejectReason reason, const char* topic, const std::string& detail);
  void publish_odometry(Timestamp now);
  void publish_static_transforms(Timestamp now);
  void publish_plan(Timestamp now);
  void publish_waypoint(Timestamp now);
  void publish_status(Timestamp now);
  void publish_diagnostics(Timestamp now);
  std::string change_key() const;

  ApiConfig config_;
  Runtime& runtime_;
  InstructionSink instruct_;
  std::string hardware_id_;
  std::shared_ptr<Observed> observed_;
  RateLimitedLog log_;

  dds::Reader<dds::msg::String> instruction_in_;
  dds::Reader<dds::msg::Empty> cancel_in_;
  dds::Reader<dds::msg::Bool> estop_in_;
  dds::Reader<dds::msg::Empty> estop_release_in_;
  dds::Reader<dds::msg::Twist> teleop_in_;
  dds::Writer<dds::msg::Odometry> odom_out_;
  dds::Writer<dds::msg::Path> plan_out_;
  dds::Writer<dds::msg::PoseStamped> waypoint_out_;
  dds::Writer<dds::msg::String> status_out_;
  dds::Writer<dds::msg::DiagnosticArray> diagnostics_out_;
  dds::Writer<dds::msg::TFMessage> tf_out_;         // with api.publish_tf
  dds::Writer<dds::msg::TFMessage> tf_static_out_;  // with api.publish_tf_static
  bool static_published_ = false;

  api::TokenBucket instruction_bucket_;
  api::TokenBucket cancel_bucket_;
  api::TokenBucket release_bucket_;
  api::TokenBucket teleop_bucket_;
  api::RejectCounters rejects_;
  api::CommandCounts commands_;
  std::optional<api::LastInstruction> last_instruction_;

  Timestamp next_odom_ = 0;
  Timestamp next_status_ = 0;
  Timestamp next_diagnostics_ = 0;
  Timestamp last_status_ = 0;
  std::string last_key_;
  std::uint64_t plan_seq_ = 0;
  std::uint64_t waypoint_seq_ = 0;
  Pose2 waypoint_target_;
  api::DiagnosticsReport last_diagnostics_;
};

}  // namespace robostral
