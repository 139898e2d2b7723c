#include "daemon/recording/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "controllers/control_loop.hpp"
#include "daemon/recording/mcap_reader.hpp"
#include "daemon/recording/recorded_config.hpp"
#include "daemon/recording/replay_platform.hpp"
#include "daemon/recording/ros2_cdr_decoders.hpp"
#include "daemon/runtime/make_runtime_policy.hpp"
#include "planner/frame_history.hpp"
#include "planner/reply_reader.hpp"
#include "sim/robot/sim_robot.hpp"

namespace robostral::recording {
namespace {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

// The seqs the runtime gives the STOP waypoints a cancel injects (Runtime::stop_waypoint_seq_).
constexpr std::uint64_t kCancelStopSeq = 1'000'000'000;

struct OdomTick {
  Timestamp t = 0;
  Pose2 pose;
  Twist2 measured;
};

struct RecordedChunk {
  std::uint64_t seq = 0;
  std::uint64_t waypoint_seq = 0;
  Timestamp t0 = 0;
  Duration dt = 0;
  Pose2 origin;
  std::vector<Pose2> poses;  // relative to the base at t0
};

struct Recording {
  std::optional<RecordedConfig> config;
  std::vector<OdomTick> odometry;
  std::map<Timestamp, Twist2> commands;
  std::map<Timestamp, std::vector<Pose2>> paths;  // odom frame, by t0
  std::vector<nlohmann::json> chunk_meta;
  std::vector<nlohmann::json> exchanges;
};

// Header stamps are wall-clock time; the JSON channels (chunk t0, exchanges) and the runtime that
// replay re-runs are on the recorded runtime's clock.
void back_to_runtime_clock(Recording& recording, std::int64_t wall_minus_monotonic_ns) {
  if (wall_minus_monotonic_ns == 0) return;
  for (OdomTick& tick : recording.odometry) tick.t -= wall_minus_monotonic_ns;
  std::map<Timestamp, Twist2> commands;
  for (const auto& [t, twist] : recording.commands) commands.emplace(t - wall_minus_monotonic_ns, twist);
  recording.commands = std::move(commands);
  std::map<Timestamp, std::vector<Pose2>> paths;
  for (auto& [t, poses] : recording.paths) paths.emplace(t - wall_minus_monotonic_ns, std::move(poses));
  recording.paths = std::move(paths);
}

Status read_recording(const std::vector<std::string>& files, Recording& out) {
  for (const std::string& file : files) {
    Result<McapSummary> summary =
        read_mcap(file, [&out, &file](const McapChannel& channel, const McapMessageView& message) -> Status {
          const std::string& topic = channel.topic;
          const auto where = [&](const Status& s) {
            return Status(s.code(), file + ": " + topic + " at " + std::to_string(message.log_time) + ": " +
                                        s.message());
          };
          if (topic == "/robostral/config") {
            if (out.config) return Status::ok();  // latched: repeated at the start of every file
            Result<std::string> text = decode_string(message.data);
            if (!text) return where(text.status());
            Result<RecordedConfig> config = parse_recorded_config(*text);
            if (!config) return where(config.status());
            out.config = std::move(config).value();
          } else if (topic == "/odom") {
            Result<DecodedOdometry> odom = decode_odometry(message.data);
            if (!odom) return where(odom.status());
            out.odometry.push_back({odom->stamp, odom->pose, odom->twist});
          } else if (topic == "/cmd_vel") {
            Result<DecodedTwistStamped> cmd = decode_twist_stamped(message.data);
            if (!cmd) return where(cmd.status());
            out.commands[cmd->stamp] = cmd->twist;
          } else if (topic == "/robostral/plan") {
            Result<DecodedPath> path = decode_path(message.data);
            if (!path) return where(path.status());
            out.paths[path->stamp] = std::move(path->poses);
          } else if (topic == "/robostral/chunk" || topic == "/robostral/vlm") {
            Result<std::string> text = decode_string(message.data);
            if (!text) return where(text.status());
            nlohmann::json json = nlohmann::json::parse(*text, nullptr, false);
            if (!json.is_object()) return where(Status(StatusCode::kInvalidArgument, "not a JSON object"));
            (topic == "/robostral/chunk" ? out.chunk_meta : out.exchanges).push_back(std::move(json));
          }
          return Status::ok();
        });
    if (!summary) return summary.status();
  }
  if (!out.config) {
    return Status(StatusCode::kInvalidArgument,
                  "no /robostral/config in the recording: it was not written by robostral-navd's recorder");
  }
  back_to_runtime_clock(out, out.config->wall_minus_monotonic_ns);
  std::sort(out.odometry.begin(), out.odometry.end(),
            [](const OdomTick& a, const OdomTick& b) { return a.t < b.t; });
  return Status::ok();
}

Pose2 pose_of(const nlohmann::json& xyz) {
  return {xyz.at(0).get<double>(), xyz.at(1).get<double>(), xyz.at(2).get<double>()};
}

std::vector<RecordedChunk> chunks_of(const Recording& recording, std::vector<std::string>& notes) {
  std::vector<RecordedChunk> chunks;
  std::uint64_t without_path = 0;
  for (const nlohmann::json& meta : recording.chunk_meta) {
    RecordedChunk c;
    c.seq = meta.value("seq", std::uint64_t{0});
    c.waypoint_seq = meta.value("waypoint_seq", std::uint64_t{0});
    c.t0 = meta.value("t0", Timestamp{0});
    c.dt = meta.value("dt", Duration{0});
    c.origin = pose_of(meta.at("origin"));
    const auto path = recording.paths.find(c.t0);
    if (path == recording.paths.end()) {
      ++without_path;
      continue;
    }
    const Pose2 to_base = c.origin.inverse();
    for (const Pose2& p : path->second) c.poses.push_back(to_base.compose(p));
    chunks.push_back(std::move(c));
  }
  std::sort(chunks.begin(), chunks.end(),
            [](const RecordedChunk& a, const RecordedChunk& b) { return a.seq < b.seq; });
  if (without_path > 0)
    notes.push_back(std::to_string(without_path) + " chunk(s) without their path: skipped");
  if (!chunks.empty() && chunks.back().seq - chunks.front().seq + 1 != chunks.size()) {
    notes.push_back(
        "the recording misses " + std::to_string(chunks.back().seq - chunks.front().seq + 1 - chunks.size()) +
        " chunk(s) (the io thread saw only the newest): the policy's odometry history may differ");
  }
  return chunks;
}

class Comparison {
 public:
  Comparison(std::string stream, double tolerance) : tolerance_(tolerance) {
    out_.stream = std::move(stream);
  }
  void add(Timestamp t, double difference, const std::string& detail) {
    ++out_.compared;
    if (!(difference <= tolerance_)) {  // NaN counts as a difference
      ++out_.differing;
      if (!out_.first_time) {
        out_.first_time = t;
        out_.first_difference = difference;
        out_.first_detail = detail;
      }
    }
    if (difference > out_.max_difference || std::isnan(difference)) {
      out_.max_difference = difference;
      if (std::isnan(difference)) out_.max_difference = kInfinite;
      out_.max_time = t;
    }
  }
  StreamComparison result() const { return out_; }

 private:
  double tolerance_;
  StreamComparison out_;
};

std::string fmt(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

double pose_difference(const Pose2& a, const Pose2& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(wrap_angle(a.theta - b.theta))});
}

Waypoint recorded_waypoint(const nlohmann::json& w) {
  Waypoint out;
  out.seq = w.value("seq", std::uint64_t{0});
  const std::string mode = w.value("mode", "stop");
  out.mode = mode == "point"          ? WaypointMode::kPoint
             : mode == "displacement" ? WaypointMode::kDisplacement
                                      : WaypointMode::kStop;
  out.u_px = w.value("u_px", 0.0);
  out.v_px = w.value("v_px", 0.0);
  out.dx_m = w.value("dx_m", 0.0);
  out.dy_m = w.value("dy_m", 0.0);
  out.dtheta_rad = w.value("dtheta_rad", 0.0);
  out.context_frame_id = w.value("context_frame_id", std::uint64_t{0});
  out.context_time = w.value("context_time", Timestamp{0});
  return out;
}

// Re-reads every recorded reply; returns the replayed waypoints by the recorded seq they stand for.
std::map<std::uint64_t, Waypoint> replay_waypoints(const Recording& recording, const ReplayTolerances& tol,
                                                   std::vector<StreamComparison>& streams) {
  const DaemonConfig& config = recording.config->config;
  const planner::OutputParser parser(config.planner);
  const planner::AnswerValidator validator(config.planner);
  Comparison cmp("waypoints", tol.waypoint);
  std::map<std::uint64_t, Waypoint> replayed;
  std::uint64_t next_seq = 1;  // seqs the replay gives answers the recording rejected
  for (const nlohmann::json& e : recording.exchanges) {
    const std::string outcome = e.value("outcome", "");
    if (outcome != "waypoint" && outcome != "rejected") continue;  // no answer to re-read
    const Timestamp t = e.value("answered_time", Timestamp{0});
    const auto size = [&e](const char* key) {
      const nlohmann::json& s = e.at(key);
      return cv::Size(s.at(0).get<int>(), s.at(1).get<int>());
    };
    const planner::ReplyReading reading = planner::read_reply(
        e.value("reply", ""), parser, validator,
        planner::ImageContext{size("sent_size"), e.value("image_count", 1)}, size("native_size"));
    const auto* rejection = std::get_if<planner::Rejection>(&reading.result);
    if (outcome == "rejected") {
      const std::string recorded = e.value("reason", "");
      if (rejection != nullptr) {
        const std::string now(planner::to_string(rejection->reason));
        cmp.add(t, now == recorded ? 0.0 : kInfinite,
                "rejected as " + recorded + ", replay rejects as " + now);
      } else {
        cmp.add(t, kInfinite, "rejected (" + recorded + "), replay accepts it");
      }
      continue;
    }
    const Waypoint recorded = recorded_waypoint(e.at("waypoint"));
    next_seq = std::max(next_seq, recorded.seq + 1);
    if (rejection != nullptr) {
      cmp.add(t, kInfinite,
              "waypoint " + std::to_string(recorded.seq) + " recorded, replay rejects it (" +
                  std::string(planner::to_string(rejection->reason)) + ": " + rejection->detail + ")");
      continue;
    }
    Waypoint w = std::get<Waypoint>(reading.result);
    w.seq = recorded.seq;
    w.context_frame_id = recorded.context_frame_id;
    w.context_time = recorded.context_time;
    replayed[w.seq] = w;
    const double difference =
        w.mode != recorded.mode
            ? kInfinite
            : std::max({std::abs(w.u_px - recorded.u_px), std::abs(w.v_px - recorded.v_px),
                        std::abs(w.dx_m - recorded.dx_m), std::abs(w.dy_m - recorded.dy_m),
                        std::abs(w.dtheta_rad - recorded.dtheta_rad)});
    cmp.add(t, difference,
            "waypoint " + std::to_string(w.seq) + ": recorded " + std::string(to_string(recorded.mode)) +
                " (u " + fmt(recorded.u_px) + ", v " + fmt(recorded.v_px) + ", dx " + fmt(recorded.dx_m) +
                ", dy " + fmt(recorded.dy_m) + ", dtheta " + fmt(recorded.dtheta_rad) + "), replay " +
                std::string(to_string(w.mode)) + " (u " + fmt(w.u_px) + ", v " + fmt(w.v_px) + ", dx " +
                fmt(w.dx_m) + ", dy " + fmt(w.dy_m) + ", dtheta " + fmt(w.dtheta_rad) + ")");
  }
  streams.push_back(cmp.result());
  return replayed;
}

const OdomTick* tick_at(const std::vector<OdomTick>& ticks, Timestamp t) {
  const auto it =
      std::lower_bound(ticks.begin(), ticks.end(), t, [](const OdomTick& a, Timestamp b) { return a.t < b; });
  return it != ticks.end() && it->t == t ? &*it : nullptr;
}

// The waypoint a recorded chunk was planned for, as the replayed policy had it. `current` is the
// one the previous chunk had: a chunk without a waypoint seq keeps it.
const Waypoint* waypoint_for(const RecordedChunk& c, const std::map<std::uint64_t, Waypoint>& waypoints,
                             const Waypoint* current, Waypoint& cancel_stop) {
  if (c.waypoint_seq >= kCancelStopSeq) {
    cancel_stop.seq = c.waypoint_seq;
    cancel_stop.mode = WaypointMode::kStop;
    return &cancel_stop;
  }
  if (c.waypoint_seq == 0) return current;
  // The replayed waypoint it was planned for; when the replay rejected that answer, the newest
  // replayed one before it (what the policy would then have had).
  auto it = waypoints.upper_bound(c.waypoint_seq);
  return it == waypoints.begin() ? nullptr : &std::prev(it)->second;
}

// Compares a replayed chunk with the recorded one, pose by pose; the detail names the worst pose.
void compare_chunk(Comparison& cmp, const RecordedChunk& c, const ActionChunk& out) {
  double difference = out.count != c.poses.size() || out.dt != c.dt || out.t0 != c.t0 ? kInfinite : 0.0;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < std::min(out.count, c.poses.size()); ++i) {
    const double d = pose_difference(out.poses[i], c.poses[i]);
    if (d > difference) {
      difference = d;
      worst = i;
    }
  }
  std::string detail =
      "chunk " + std::to_string(c.seq) + " (waypoint " + std::to_string(c.waypoint_seq) + ")";
  if (out.count != c.poses.size()) {
    detail +=
        ": " + std::to_string(c.poses.size()) + " poses recorded, " + std::to_string(out.count) + " replayed";
  } else if (worst < out.count) {
    const Pose2& a = c.poses[worst];
    const Pose2& b = out.poses[worst];
    detail += ": pose " + std::to_string(worst) + " recorded (" + fmt(a.x) + ", " + fmt(a.y) + ", " +
              fmt(a.theta) + "), replay (" + fmt(b.x) + ", " + fmt(b.y) + ", " + fmt(b.theta) + ")";
  }
  cmp.add(c.t0, difference, detail);
}

// The policy, re-run at every recorded chunk on the base state it had; returns the replayed chunks.
Result<std::vector<ActionChunk>> replay_chunks(const Recording& recording,
                                               const std::map<std::uint64_t, Waypoint>& waypoints,
                                               const ReplayTolerances& tol, ReplayReport& report) {
  const RecordedConfig& recorded = *recording.config;
  ManualClock clock(report.start);
  Result<std::unique_ptr<Policy>> policy = make_runtime_policy(recorded.config, recorded.capabilities, clock);
  if (!policy)
    return Status(policy.status().code(), "replay: the recorded policy: " + policy.status().message());
  const std::vector<RecordedChunk> chunks = chunks_of(recording, report.notes);
  Comparison chunk_cmp("chunks", tol.chunk);
  OdometryHistory history;
  std::vector<ActionChunk> replayed_chunks;
  const Waypoint* current = nullptr;
  Waypoint cancel_stop;
  std::uint64_t odometry_misses = 0;
  for (const RecordedChunk& c : chunks) {
    const OdomTick* tick = tick_at(recording.odometry, c.t0);
    if (tick == nullptr) ++odometry_misses;
    PolicyInput input;
    input.now = c.t0;
    input.base.stamp = c.t0;
    input.base.pose = c.origin;  // exactly the pose the policy had (the odometry's, as JSON)
    if (tick != nullptr) input.base.twist = tick->measured;
    if (history.empty() || c.t0 > history.newest_time()) history.push(c.t0, c.origin);
    input.history = &history;
    current = waypoint_for(c, waypoints, current, cancel_stop);
    input.waypoint = current;
    ActionChunk out;
    Status s = (*policy)->plan(input, out);
    (void)s;  // the fallback always fills the chunk; an error means a stop chunk, compared as such
    out.seq = c.seq;
    out.waypoint_seq = c.waypoint_seq;
    replayed_chunks.push_back(out);
    compare_chunk(chunk_cmp, c, out);
  }
  report.streams.push_back(chunk_cmp.result());
  if (odometry_misses > 0) {
    report.notes.push_back(std::to_string(odometry_misses) +
                           " chunk(s) without a recorded tick at t0: velocity taken as zero");
  }
  return replayed_chunks;
}

// The simulated robot's wheel kinematics when the recording was made in simulation; null (a replay at
// the twist level, noted) for a real platform, whose kinematics the recording does not hold.
std::unique_ptr<sim::SimRobot> recorded_kinematics(const DaemonConfig& config,
                                                   std::vector<std::string>& notes) {
  if (config.platform.type == "sim") return std::make_unique<sim::SimRobot>(config.platform.sim, "replay");
  notes.push_back("platform " + config.platform.type +
                  ": replayed at the twist level (its wheel kinematics are not in the recording), so wheel "
                  "speed limits are not applied");
  return nullptr;
}

void compare_command(Comparison& cmp, Timestamp t, const Twist2& recorded, const Twist2& replayed) {
  const double d = std::max({std::abs(recorded.vx - replayed.vx), std::abs(recorded.vy - replayed.vy),
                             std::abs(recorded.wz - replayed.wz)});
  cmp.add(t, d,
          "recorded (" + fmt(recorded.vx) + ", " + fmt(recorded.vy) + ", " + fmt(recorded.wz) +
              "), replay (" + fmt(replayed.vx) + ", " + fmt(replayed.vy) + ", " + fmt(replayed.wz) + ")");
}

// The control loop, on every recorded tick, with the replayed chunks delivered when the recorded
// run's control loop could first see them (the first tick after their t0).
Status replay_commands(const Recording& recording, const std::vector<ActionChunk>& replayed_chunks,
                       const ReplayTolerances& tol, ReplayReport& report) {
  const RecordedConfig& recorded = *recording.config;
  const DaemonConfig& config = recorded.config;
  const std::unique_ptr<sim::SimRobot> kinematics_owner = recorded_kinematics(config, report.notes);
  ReplayPlatform platform(recorded.capabilities, kinematics_owner ? kinematics_owner->kinematics() : nullptr);
  ControlMailboxes mailboxes;
  const auto period = static_cast<Duration>(1e9 / config.rt.control.rate_hz);
  ControlLoop control(platform, config.controller, mailboxes, period);
  Comparison cmd_cmp("commands", tol.command);
  if (!recording.odometry.empty()) {
    if (Status s = control.start(recording.odometry.front().t); !s) return s;
    std::size_t next_chunk = 0;
    ControlTelemetry drained;
    for (const OdomTick& tick : recording.odometry) {
      bool delivered = false;
      while (next_chunk < replayed_chunks.size() && replayed_chunks[next_chunk].t0 < tick.t) {
        ++next_chunk;
        delivered = true;
      }
      if (delivered) mailboxes.chunks.write(replayed_chunks[next_chunk - 1]);
      platform.set_measured(tick.measured);
      control.step(tick.t);
      static_cast<void>(control.reconnect_once());  // the daemon's reconnect thread, between ticks
      while (mailboxes.telemetry.try_pop(drained)) {
      }
      const auto recorded_cmd = recording.commands.find(tick.t);
      if (recorded_cmd != recording.commands.end()) {
        compare_command(cmd_cmp, tick.t, recorded_cmd->second, platform.last_command());
      }
    }
  }
  report.streams.push_back(cmd_cmp.result());
  return Status::ok();
}

}  // namespace

Result<ReplayReport> replay_recording(const std::vector<std::string>& files, const ReplayTolerances& tol) {
  if (files.empty()) return Status(StatusCode::kInvalidArgument, "replay: no recording files given");
  Recording recording;
  if (Status s = read_recording(files, recording); !s) return s;
  ReplayReport report;
  const DaemonConfig& config = recording.config->config;
  if (!recording.odometry.empty()) report.start = recording.odometry.front().t;

  const std::map<std::uint64_t, Waypoint> waypoints = replay_waypoints(recording, tol, report.streams);
  if (config.policy.kind != "geometric") {
    report.notes.push_back(
        "policy " + config.policy.kind +
        ": chunks and commands not compared (its input frames are recorded only as JPEG at "
        "recording.camera_rate_hz)");
    return report;
  }
  Result<std::vector<ActionChunk>> chunks = replay_chunks(recording, waypoints, tol, report);
  if (!chunks) return chunks.status();
  if (Status s = replay_commands(recording, *chunks, tol, report); !s) return s;
  return report;
}

}  // namespace robostral::recording
