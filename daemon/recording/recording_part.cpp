#include "daemon/recording/recording_part.hpp"

#include <spdlog/spdlog.h>

#include <ctime>
#include <nlohmann/json.hpp>

#include "core/image_codec.hpp"
#include "daemon/recording/recorded_config.hpp"
#include "daemon/recording/recorder.hpp"
#include "daemon/recording/ros2_cdr_messages.hpp"

namespace robostral::recording {
namespace {

constexpr std::size_t kRememberedFrames = 256;

nlohmann::json waypoint_json(const Waypoint& w) {
  return {{"seq", w.seq},
          {"mode", std::string(to_string(w.mode))},
          {"u_px", w.u_px},
          {"v_px", w.v_px},
          {"dx_m", w.dx_m},
          {"dy_m", w.dy_m},
          {"dtheta_rad", w.dtheta_rad},
          {"context_frame_id", w.context_frame_id},
          {"context_time", w.context_time}};
}

}  // namespace

std::string default_recording_name() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "robostral-%Y%m%d-%H%M%S", &utc);
  return text;
}

RecordingPart::RecordingPart(Runtime& runtime, const RecordingConfig& config, std::string name)
    : RecordingPart(runtime, config, std::make_unique<Recorder>(config, std::move(name))) {}

RecordingPart::RecordingPart(Runtime& runtime, const RecordingConfig& config,
                             std::unique_ptr<RecordSink> sink, RecordWriterLimits limits)
    : runtime_(runtime), config_(config), wall_offset_(wall_clock_now() - runtime.clock().now()) {
  register_topics(*sink);
  writer_ = std::make_unique<RecordWriter>(std::move(sink), limits);  // the sink is its thread's from here
  if (config_.camera_rate_hz > 0.0) camera_period_ = static_cast<Duration>(1e9 / config_.camera_rate_hz);
  runtime_.planner().enable_exchange_log();
  runtime_.add_telemetry_observer([this](const ControlTelemetry& record) { on_telemetry(record); });
}

RecordingPart::~RecordingPart() {
  (void)writer_->stop();
}

void RecordingPart::register_topics(RecordSink& sink) {
  const auto add = [this, &sink](const char* topic, const MessageSchema& schema) {
    const std::uint16_t id = sink.add_topic(topic, schema);
    topics_.emplace_back(topic, id);
    return id;
  };
  config_ch_ = add("/robostral/config", string_schema());
  state_ch_ = add("/robostral/state", string_schema());
  odom_ch_ = add("/odom", odometry_schema());
  cmd_ch_ = add("/cmd_vel", twist_stamped_schema());
  plan_ch_ = add("/robostral/plan", path_schema());
  chunk_ch_ = add("/robostral/chunk", string_schema());
  waypoint_ch_ = add("/robostral/waypoint", pose_stamped_schema());
  vlm_ch_ = add("/robostral/vlm", string_schema());
  image_ch_ = add("/camera/image/compressed", compressed_image_schema());
  diag_ch_ = add("/diagnostics", diagnostic_array_schema());
  tf_ch_ = add("/tf", tf_message_schema());
  tf_static_ch_ = add("/tf_static", tf_message_schema());
}

RecordingCounters RecordingPart::counters() const {
  const RecordWriterCounters w = writer_->counters();
  RecordingCounters c;
  c.messages = w.written;
  c.write_errors = w.write_errors;
  c.dropped = w.dropped_paused;
  c.dropped_queue_full = w.dropped_queue_full + w.dropped_at_stop;
  c.frames = frames_;
  c.exchanges = exchanges_written_;
  return c;
}

std::uint16_t RecordingPart::channel(const std::string& topic) const {
  for (const auto& [name, id] : topics_) {
    if (name == topic) return id;
  }
  return 0;
}

std::map<std::string, std::uint64_t> RecordingPart::written_per_topic() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [name, id] : topics_) out[name] = writer_->messages_written(id);
  return out;
}

// On the io thread: hands the encoded record to the writer thread and never waits for the disk.
void RecordingPart::write(std::uint16_t channel, Timestamp t, std::vector<std::uint8_t> data, bool latched) {
  if (stopped_) return;
  if (!started_) {
    // Every file starts with the configuration (latched), so each one replays on its own.
    started_ = true;
    const std::string json =
        recorded_config_json(runtime_.config(), runtime_.platform().capabilities(), wall_offset_);
    write(config_ch_, t, encode_string(json), true);
    const ApiConfig& api = runtime_.config().api;
    const auto mount = camera_mount_transforms(runtime_.config().camera.geometry.mount, api.base_frame,
                                               api.camera_frame, api.camera_optical_frame);
    write(tf_static_ch_, t, encode_tf_message(stamp_of(t), mount), true);
  }
  (void)writer_->push(channel, t + wall_offset_, std::move(data),
                      latched);  // a drop is counted by the writer
}

void RecordingPart::on_telemetry(const ControlTelemetry& record) {
  if (record.kind != ControlTelemetry::Kind::kTick) return;
  poses_.push(record.stamp, record.pose);
  BaseState state;
  state.stamp = record.stamp;
  state.pose = record.pose;
  state.twist = record.measured;
  const ApiConfig& api = runtime_.config().api;
  const RosTime stamp = stamp_of(record.stamp);
  write(odom_ch_, record.stamp, encode_odometry(stamp, api.odom_frame, api.base_frame, state));
  const FrameTransform base[] = {planar_transform(api.odom_frame, api.base_frame, record.pose)};
  write(tf_ch_, record.stamp, encode_tf_message(stamp, base));
  write(cmd_ch_, record.stamp, encode_twist_stamped(stamp, api.base_frame, record.command));
}

void RecordingPart::record_frame(const Frame& frame) {
  if (recorded_frames_.contains(frame.id)) return;
  if (frame.image.empty()) return;
  Result<std::vector<std::uint8_t>> encoded = encode_jpeg(frame.image, config_.jpeg_quality);
  if (!encoded) return;
  std::vector<std::uint8_t>& jpeg = *encoded;
  recorded_frames_.insert(frame.id);
  recorded_order_.push_back(frame.id);
  if (recorded_order_.size() > kRememberedFrames) {
    recorded_frames_.erase(recorded_order_.front());
    recorded_order_.erase(recorded_order_.begin());
  }
  write(image_ch_, frame.capture_time,
        encode_compressed_image(stamp_of(frame.capture_time), runtime_.config().api.camera_optical_frame,
                                "jpeg", jpeg));
  ++frames_;
}

void RecordingPart::record_exchanges() {
  exchanges_.clear();
  runtime_.planner().take_exchanges(exchanges_);
  for (const planner::VlmExchange& e : exchanges_) {
    // The frame the call was made on, so the request's frame ids resolve in the recording.
    if (FramePtr frame = runtime_.frames().find(e.frame_id)) record_frame(*frame);
    nlohmann::json json = {{"frame_id", e.frame_id},
                           {"frame", runtime_.config().camera.name + "/" + std::to_string(e.capture_time)},
                           {"capture_time", e.capture_time},
                           {"sent_time", e.sent_time},
                           {"answered_time", e.answered_time},
                           {"native_size", {e.native_width, e.native_height}},
                           {"sent_size", {e.sent_width, e.sent_height}},
                           {"image_count", e.image_count},
                           {"outcome", std::string(to_string(e.outcome))},
                           {"reason", e.reason},
                           {"reply", e.reply},
                           {"error", e.error}};
    nlohmann::json request = nlohmann::json::parse(e.request, nullptr, false);
    json["request"] = request.is_discarded() ? nlohmann::json(e.request) : std::move(request);
    if (e.waypoint) json["waypoint"] = waypoint_json(*e.waypoint);
    write(vlm_ch_, e.answered_time,
          encode_string(json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
    ++exchanges_written_;
  }
}

void RecordingPart::record_plan(const PlannedChunk& plan) {
  const ActionChunk& chunk = plan.chunk;
  path_scratch_.clear();
  for (std::size_t i = 0; i < chunk.count; ++i) path_scratch_.push_back(plan.origin.compose(chunk.poses[i]));
  write(plan_ch_, chunk.t0, encode_path(stamp_of(chunk.t0), runtime_.config().api.odom_frame, path_scratch_));
  const nlohmann::json meta = {
      {"seq", chunk.seq},     {"waypoint_seq", chunk.waypoint_seq},
      {"t0", chunk.t0},       {"dt", chunk.dt},
      {"count", chunk.count}, {"origin", {plan.origin.x, plan.origin.y, plan.origin.theta}}};
  write(chunk_ch_, chunk.t0, encode_string(meta.dump()));
}

void RecordingPart::record_waypoint(const Waypoint& waypoint) {
  // The target in the odometry frame: the base at the context frame's time, moved by (dx, dy, dθ).
  const std::optional<Pose2> base = poses_.pose_at(waypoint.context_time, millis(50));
  const Pose2 origin = base ? *base : runtime_.snapshot().pose;
  const Pose2 target = origin.compose({waypoint.dx_m, waypoint.dy_m, waypoint.dtheta_rad});
  write(waypoint_ch_, waypoint.context_time,
        encode_pose_stamped(stamp_of(waypoint.context_time), runtime_.config().api.odom_frame, target));
}

void RecordingPart::record_state(Timestamp now) {
  const LifecycleState state = runtime_.state();
  const std::string& reason = runtime_.state_reason();
  if (last_state_ == state && last_reason_ == reason) return;
  last_state_ = state;
  last_reason_ = reason;
  const nlohmann::json json = {{"state", std::string(to_string(state))},
                               {"reason", reason},
                               {"instruction", runtime_.snapshot().instruction}};
  write(state_ch_, now, encode_string(json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)),
        true);
}

void RecordingPart::record_diagnostics(Timestamp now) {
  const RuntimeSnapshot& snap = runtime_.snapshot();
  const planner::PlannerCounters planner = runtime_.planner().counters();
  const auto n = [](std::uint64_t v) { return std::to_string(v); };
  std::vector<DiagnosticEntry> entries;
  entries.push_back({snap.missed_deadlines_in_a_row > 0 ? std::uint8_t{1} : std::uint8_t{0},
                     "robostral/control",
                     std::string(to_string(snap.control_mode)),
                     {{"ticks", n(snap.control_ticks)},
                      {"missed_deadlines_in_a_row", n(snap.missed_deadlines_in_a_row)},
                      {"telemetry_drops", n(snap.telemetry_drops)}}});
  entries.push_back(
      {planner.timeouts + planner.http_errors + planner.unavailable > 0 ? std::uint8_t{1} : std::uint8_t{0},
       "robostral/planner",
       std::string(to_string(runtime_.state())),
       {{"calls", n(planner.calls)},
        {"successes", n(planner.successes)},
        {"rejects", n(planner.total_rejects())},
        {"timeouts", n(planner.timeouts)},
        {"http_errors", n(planner.http_errors)},
        {"exchanges_dropped", n(runtime_.planner().exchanges_dropped())}}});
  const RecordingCounters recording = counters();
  const bool behind = recording.dropped_queue_full > 0;
  entries.push_back({recording.write_errors > 0 || behind ? std::uint8_t{1} : std::uint8_t{0},
                     "robostral/recording",
                     recording.write_errors > 0 ? "write errors"
                     : behind                   ? "writer behind: records dropped"
                                                : "ok",
                     {{"messages", n(recording.messages)},
                      {"write_errors", n(recording.write_errors)},
                      {"dropped", n(recording.dropped)},
                      {"dropped_queue_full", n(recording.dropped_queue_full)},
                      {"frames", n(recording.frames)},
                      {"files", n(writer_->counters().files)}}});
  write(diag_ch_, now, encode_diagnostic_array(stamp_of(now), entries));
}

void RecordingPart::step(Timestamp now) {
  if (stopped_) return;
  record_state(now);
  record_exchanges();
  const RuntimeSnapshot& snap = runtime_.snapshot();
  if (snap.waypoint && snap.waypoint->seq != last_waypoint_seq_) {
    last_waypoint_seq_ = snap.waypoint->seq;
    record_waypoint(*snap.waypoint);
  }
  if (snap.plan && snap.plan->chunk.seq != last_plan_seq_) {
    last_plan_seq_ = snap.plan->chunk.seq;
    record_plan(*snap.plan);
  }
  if (camera_period_ > 0 && now >= next_frame_) {
    FramePtr frame = runtime_.frames().latest();
    if (frame && frame->id != last_frame_id_) {
      last_frame_id_ = frame->id;
      record_frame(*frame);
      next_frame_ = now + camera_period_;
    }
  }
  if (now >= next_diagnostics_) {
    record_diagnostics(now);
    next_diagnostics_ = now + seconds(1.0);
  }
}

void RecordingPart::stop(Timestamp now) {
  if (stopped_) return;
  step(now);
  stopped_ = true;
  if (!writer_->stop()) return;  // logged by the writer; its files stay its own
  const RecordingCounters c = counters();
  const std::vector<std::string> written = files();
  if (!written.empty()) {
    spdlog::info(
        "recording: {} messages in {} file(s), the newest {}; {} dropped (writer behind), {} write errors",
        c.messages, written.size(), written.back(), c.dropped_queue_full, c.write_errors);
  }
}

}  // namespace robostral::recording
