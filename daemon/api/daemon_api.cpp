#include "daemon/api/daemon_api.hpp"

#include <algorithm>
#include <string_view>

#include "daemon/api/api_topics.hpp"
#include "daemon/api/ros_api_messages.hpp"
#include "drivers/dds/ros_conversions.hpp"

namespace robostral {
namespace {

Duration period_of(double rate_hz) {
  return static_cast<Duration>(1e9 / rate_hz);
}

// The wall-clock time of something that happened at `t` on the runtime's clock: its age on that
// clock, back from the wall clock's now (so the stamps follow the wall clock as NTP sets it).
std::int64_t wall_ns_at(Timestamp t, Timestamp now) {
  return wall_clock_now() - (now - t);
}

// The text of a refused instruction in the status and the log: bounded, whatever was sent.
std::string excerpt(const std::string& text) {
  constexpr std::size_t kMax = 200;
  return text.size() <= kMax ? text : text.substr(0, kMax) + "...";
}

// Opens the API's readers and writers one after another. After the first failure it opens nothing
// more and keeps that failure, so that create() reports the first endpoint that could not be opened.
class EndpointOpener {
 public:
  explicit EndpointOpener(dds::Participant& participant) : participant_(participant) {}

  // `endpoint` is a dds::Reader<T> or dds::Writer<T>.
  template <typename Endpoint>
  void operator()(Endpoint& endpoint, std::string_view ros_topic, dds::QosProfile qos) {
    if (!status_) return;
    Result<Endpoint> created = Endpoint::create(participant_, ros_topic, qos);
    if (!created) {
      status_ = Status(created.status().code(), "DDS API: " + created.status().message());
      return;
    }
    endpoint = std::move(created).value();
  }
  const Status& status() const { return status_; }

 private:
  dds::Participant& participant_;
  Status status_;
};

}  // namespace

DaemonApi::DaemonApi(const ApiConfig& config, Runtime& runtime, InstructionSink instruct,
                     std::string hardware_id)
    : config_(config),
      runtime_(runtime),
      instruct_(std::move(instruct)),
      hardware_id_(std::move(hardware_id)),
      observed_(std::make_shared<Observed>()),
      instruction_bucket_(config.command_rate_hz, config.command_burst),
      cancel_bucket_(config.command_rate_hz, config.command_burst),
      release_bucket_(config.command_rate_hz, config.command_burst),
      teleop_bucket_(config.teleop_rate_hz, 10) {}

Result<std::unique_ptr<DaemonApi>> DaemonApi::create(const ApiConfig& config, Runtime& runtime,
                                                     dds::Participant& participant, InstructionSink instruct,
                                                     std::string hardware_id) {
  if (!instruct) instruct = [&runtime](const std::string& text) { return runtime.instruct(text); };
  std::unique_ptr<DaemonApi> api(new DaemonApi(config, runtime, std::move(instruct), std::move(hardware_id)));
  EndpointOpener open(participant);
  using dds::QosProfile;
  const auto ns = [&config](std::string_view topic) { return api::namespaced(config.ros_namespace, topic); };
  open(api->instruction_in_, ns(api::kInstructionTopic), QosProfile::kRosDefault);
  open(api->cancel_in_, ns(api::kCancelTopic), QosProfile::kRosDefault);
  open(api->estop_in_, ns(api::kEstopTopic), QosProfile::kRosDefault);
  open(api->estop_release_in_, ns(api::kEstopReleaseTopic), QosProfile::kRosDefault);
  open(api->teleop_in_, ns(api::kTeleopTopic), QosProfile::kSensorData);
  open(api->odom_out_, ns(config.odom_topic), QosProfile::kRosDefault);
  open(api->plan_out_, ns(api::kPlanTopic), QosProfile::kRosDefault);
  open(api->waypoint_out_, ns(api::kWaypointTopic), QosProfile::kRosDefault);
  open(api->status_out_, ns(api::kStatusTopic), QosProfile::kRosDefault);
  open(api->diagnostics_out_, ns(api::kDiagnosticsTopic), QosProfile::kRosDefault);
  if (config.publish_tf) open(api->tf_out_, ns(api::kTfTopic), QosProfile::kRosDefault);
  if (config.publish_tf_static) open(api->tf_static_out_, ns(api::kTfStaticTopic), QosProfile::kLatched);
  if (!open.status()) return open.status();
  std::shared_ptr<Observed> observed = api->observed_;
  runtime.add_telemetry_observer([observed](const ControlTelemetry& record) {
    observed->diagnostics.on_telemetry(record);
    if (record.kind == ControlTelemetry::Kind::kTick) observed->poses.push(record.stamp, record.pose);
  });
  return api;
}

std::vector<dds_entity_t> DaemonApi::readers() const {
  return {instruction_in_.handle(), cancel_in_.handle(), estop_in_.handle(), estop_release_in_.handle(),
          teleop_in_.handle()};
}

void DaemonApi::step(Timestamp now) {
  observed_->diagnostics.on_io_step();
  take_commands(now);
  publish_static_transforms(now);
  publish_odometry(now);
  publish_plan(now);
  publish_waypoint(now);
  publish_status(now);
  publish_diagnostics(now);
}

bool DaemonApi::reject(Timestamp now, api::RejectReason reason, const char* topic,
                       const std::string& detail) {
  rejects_.add(reason);
  const std::string why(api::to_string(reason));
  log_.log(now, spdlog::level::warn, std::string("api-") + topic + "-" + why,
           std::string("DDS API: rejected a command on ") + topic + " (" + why + ")" +
               (detail.empty() ? "" : ": " + detail));
  return false;
}

void DaemonApi::on_instruction(Timestamp now, const char* data) {
  const std::string text = data != nullptr ? data : "";
  ++commands_.instruction;
  api::LastInstruction last;
  last.n = commands_.instruction;
  last.text = excerpt(text);
  api::RejectReason reason{};
  if (!instruction_bucket_.allow(now)) {
    reason = api::RejectReason::kRateLimited;
    last.reason = "rate limited: more than " + std::to_string(config_.command_burst) +
                  " instructions at once (api.command_rate_hz)";
    reject(now, reason, api::kInstructionTopic, "");
  } else if (!api::check_instruction(text, static_cast<std::size_t>(config_.max_instruction_bytes), reason)) {
    last.reason = std::string(api::to_string(reason));
    if (reason == api::RejectReason::kTooLong) {
      last.reason += ": " + std::to_string(text.size()) + " bytes, at most " +
                     std::to_string(config_.max_instruction_bytes) + " (api.max_instruction_bytes)";
    }
    reject(now, reason, api::kInstructionTopic, last.reason);
  } else if (Status s = instruct_(text); !s) {
    last.reason = s.message();
    reject(now, api::RejectReason::kRefused, api::kInstructionTopic, s.message());
  } else {
    last.accepted = true;
    spdlog::info("DDS API: instruction accepted: {}", excerpt(text));
  }
  last_instruction_ = std::move(last);
}

void DaemonApi::on_estop(Timestamp now, bool engage) {
  if (engage) {
    // Never rate limited: stopping the robot must always work. The stop goes first and its log line
    // is rate limited: a write to a slow journal must not delay it, nor a publisher at 100 Hz flood it.
    ++commands_.estop;
    runtime_.estop();
    log_.log(now, spdlog::level::warn, "api-estop", "DDS API: e-stop engaged");
    return;
  }
  // A second publisher of false (an old tool, a dashboard's idle state) must not undo a stop.
  if (commands_.estop_false_ignored++ == 0) {
    spdlog::warn(
        "DDS API: false on {} is ignored (it never releases the e-stop); release with {} "
        "(robostral-nav release). Counted in the status, logged once.",
        api::kEstopTopic, api::kEstopReleaseTopic);
  }
}

void DaemonApi::on_release(Timestamp now) {
  ++commands_.release;
  if (!release_bucket_.allow(now)) {
    reject(now, api::RejectReason::kRateLimited, api::kEstopReleaseTopic, "");
    return;
  }
  spdlog::info("DDS API: release (a fault first, then an e-stop)");
  runtime_.release();
}

void DaemonApi::take_commands(Timestamp now) {
  instruction_in_.take(
      [&](const dds::msg::String& sample, const dds_sample_info_t&) { on_instruction(now, sample.data); });
  cancel_in_.take([&](const dds::msg::Empty&, const dds_sample_info_t&) {
    ++commands_.cancel;
    if (!cancel_bucket_.allow(now)) {
      reject(now, api::RejectReason::kRateLimited, api::kCancelTopic, "");
      return;
    }
    spdlog::info("DDS API: cancel");
    runtime_.cancel();
  });
  estop_in_.take([&](const dds::msg::Bool& sample, const dds_sample_info_t&) { on_estop(now, sample.data); });
  estop_release_in_.take([&](const dds::msg::Empty&, const dds_sample_info_t&) { on_release(now); });
  teleop_in_.take([&](const dds::msg::Twist& sample, const dds_sample_info_t&) {
    ++commands_.teleop;
    const Twist2 twist = dds::from_ros_twist(sample);
    if (!api::finite(twist)) {
      reject(now, api::RejectReason::kNonFinite, api::kTeleopTopic, "");
      return;
    }
    if (!teleop_bucket_.allow(now)) {
      reject(now, api::RejectReason::kRateLimited, api::kTeleopTopic, "");
      return;
    }
    runtime_.teleop(twist);
  });
}

void DaemonApi::publish_odometry(Timestamp now) {
  if (now < next_odom_) return;
  const double rate = config_.odom_rate_hz > 0.0 ? config_.odom_rate_hz : runtime_.config().rt.io.rate_hz;
  next_odom_ += period_of(rate);
  if (next_odom_ <= now) next_odom_ = now + period_of(rate);
  const RuntimeSnapshot& snap = runtime_.snapshot();
  if (snap.control_ticks == 0) return;
  // Stamped with the tick that measured it, not with the publish time.
  const dds::msg::Time stamp = dds::to_ros_time(wall_ns_at(snap.stamp, now));
  const dds::msg::Odometry odom =
      api::odometry(snap.pose, snap.measured, stamp, config_.odom_frame, config_.base_frame);
  if (Status s = odom_out_.write(odom); !s) log_.log(now, spdlog::level::warn, "api-odom", s.message());
  if (!config_.publish_tf) return;
  const api::TfMessage tf({planar_transform(config_.odom_frame, config_.base_frame, snap.pose)}, stamp);
  if (Status s = tf_out_.write(tf.message()); !s) log_.log(now, spdlog::level::warn, "api-tf", s.message());
}

void DaemonApi::publish_static_transforms(Timestamp now) {
  if (!config_.publish_tf_static || static_published_) return;
  static_published_ = true;
  const auto mount = camera_mount_transforms(runtime_.config().camera.geometry.mount, config_.base_frame,
                                             config_.camera_frame, config_.camera_optical_frame);
  const api::TfMessage tf({mount.begin(), mount.end()}, dds::ros_now());
  if (Status s = tf_static_out_.write(tf.message()); !s) {
    log_.log(now, spdlog::level::warn, "api-tf-static", s.message());
  }
}

void DaemonApi::publish_plan(Timestamp now) {
  const RuntimeSnapshot& snap = runtime_.snapshot();
  if (!snap.plan || snap.plan->chunk.seq == plan_seq_) return;
  plan_seq_ = snap.plan->chunk.seq;
  const std::int64_t t0_wall = wall_ns_at(snap.plan->chunk.t0, now);
  const api::PathMessage path(snap.plan->chunk, snap.plan->origin, t0_wall, config_.odom_frame);
  if (Status s = plan_out_.write(path.message()); !s)
    log_.log(snap.stamp, spdlog::level::warn, "api-plan", s.message());
}

void DaemonApi::publish_waypoint(Timestamp now) {
  const RuntimeSnapshot& snap = runtime_.snapshot();
  if (!snap.waypoint || snap.waypoint->seq == waypoint_seq_) return;
  const Waypoint& w = *snap.waypoint;
  waypoint_seq_ = w.seq;
  const Pose2 base = observed_->poses.pose_at(w.context_time, millis(50)).value_or(snap.pose);
  waypoint_target_ = w.mode == WaypointMode::kStop ? base : base.compose(Pose2{w.dx_m, w.dy_m, w.dtheta_rad});
  // Stamped with the context frame's time, the base pose the target was placed from.
  const dds::msg::PoseStamped target = api::pose_stamped(
      waypoint_target_, dds::to_ros_time(wall_ns_at(w.context_time, now)), config_.odom_frame);
  if (Status s = waypoint_out_.write(target); !s) {
    log_.log(snap.stamp, spdlog::level::warn, "api-waypoint", s.message());
  }
}

std::string DaemonApi::change_key() const {
  const RuntimeSnapshot& snap = runtime_.snapshot();
  return std::string(to_string(runtime_.state())) + "|" + runtime_.state_reason() + "|" +
         std::string(to_string(snap.control_mode)) + "|" + snap.instruction + "|" +
         std::to_string(waypoint_seq_) + "|" +
         std::to_string(commands_.instruction + commands_.cancel + commands_.estop + commands_.release) +
         "|" + std::to_string(rejects_.total());
}

void DaemonApi::publish_status(Timestamp now) {
  // On every change (at most every 50 ms, so a flood of rejected commands cannot flood the status
  // too), and periodically.
  std::string key = change_key();
  const bool changed = key != last_key_ && now - last_status_ >= millis(50);
  if (!changed && now < next_status_) return;
  last_key_ = std::move(key);
  last_status_ = now;
  next_status_ = now + period_of(config_.status_rate_hz);

  const RuntimeSnapshot& snap = runtime_.snapshot();
  api::StatusInputs in;
  in.stamp_ns = wall_clock_now();
  in.state = std::string(to_string(runtime_.state()));
  in.reason = runtime_.state_reason();
  in.control_mode = std::string(to_string(snap.control_mode));
  in.instruction = snap.instruction;
  in.episodes_finished = snap.episodes_finished;
  in.pose = snap.pose;
  in.command = snap.command;
  if (snap.waypoint && waypoint_seq_ == snap.waypoint->seq) {
    in.waypoint = snap.waypoint;
    in.waypoint_target = waypoint_target_;
  }
  if (runtime_.state() == LifecycleState::kFault) in.faults.push_back(runtime_.state_reason());
  if (snap.missed_deadlines_in_a_row > 0) {
    in.faults.push_back("control: " + std::to_string(snap.missed_deadlines_in_a_row) +
                        " deadlines missed in a row");
  }
  in.commands = commands_;
  in.rejects = rejects_;
  in.last_instruction = last_instruction_;
  const std::string json = api::status_json(in);
  dds::msg::String message{};
  message.data = const_cast<char*>(json.c_str());
  if (Status s = status_out_.write(message); !s)
    log_.log(now, spdlog::level::warn, "api-status", s.message());
}

void DaemonApi::publish_diagnostics(Timestamp now) {
  if (now < next_diagnostics_) return;
  const bool first = next_diagnostics_ == 0;
  next_diagnostics_ = now + period_of(config_.diagnostics_rate_hz);
  const api::DiagnosticsFigures figures = observed_->diagnostics.figures(now, runtime_, rejects_);
  if (first) return;  // the rates need a window
  last_diagnostics_ = api::make_report(figures, hardware_id_);
  const api::DiagnosticArrayMessage message(last_diagnostics_);
  if (Status s = diagnostics_out_.write(message.message()); !s) {
    log_.log(now, spdlog::level::warn, "api-diagnostics", s.message());
  }
}

}  // namespace robostral
