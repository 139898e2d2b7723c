// CommandTrace: what a daemon's MCAP recording says the controller commanded on every control tick
// (/cmd_vel) and measured (/odom), for the fault tests: load it from a recording directory, find
// when the robot came to rest after a fault, whether it moved after a time, and every tick that
// broke the configured velocity or acceleration limits. Times are the daemon's monotonic time: the
// header stamps (wall-clock time) less the offset the recording's /robostral/config carries.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller_config.hpp"
#include "core/se2.hpp"
#include "core/status.hpp"
#include "core/time.hpp"
#include "daemon/recording/mcap_reader.hpp"
#include "daemon/recording/ros2_cdr_decoders.hpp"

namespace robostral::testing {

struct TracePoint {
  Timestamp t = 0;
  Twist2 twist;
};

struct OdomPoint {
  Timestamp t = 0;
  Pose2 pose;
};

struct CommandTrace {
  std::vector<TracePoint> commands;  // /cmd_vel, one per control tick, in time order
  std::vector<OdomPoint> odom;       // /odom, one per control tick
};

// A command this small counts as zero: the runtime's own "at rest" (daemon/runtime/runtime.cpp).
// Holding a stop pose, the tracking law's feedback still writes commands of a few 1e-4.
inline constexpr double kZeroLinear = 0.01;   // m/s
inline constexpr double kZeroAngular = 0.02;  // rad/s

inline bool is_zero(const Twist2& t) {
  return std::abs(t.vx) < kZeroLinear && std::abs(t.vy) < kZeroLinear && std::abs(t.wz) < kZeroAngular;
}

inline double speed(const Twist2& t) {
  return std::hypot(t.vx, t.vy);
}

// Every .mcap file of `directory`, in name order (the recorder's names sort by start time).
inline Result<CommandTrace> load_command_trace(const std::string& directory) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().extension() == ".mcap") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) return Status(StatusCode::kNotFound, "no .mcap recording in " + directory);
  CommandTrace trace;
  for (const std::string& file : files) {
    std::int64_t offset = 0;  // wall minus monotonic, from the file's /robostral/config (its first message)
    Result<recording::McapSummary> summary = recording::read_mcap(
        file, [&](const recording::McapChannel& channel, const recording::McapMessageView& m) -> Status {
          if (channel.topic == "/robostral/config") {
            Result<std::string> text = recording::decode_string(m.data);
            if (!text) return text.status();
            const nlohmann::json config = nlohmann::json::parse(*text, nullptr, false);
            if (config.is_object() && config.contains("clock"))
              offset = config["clock"].value("wall_minus_monotonic_ns", std::int64_t{0});
          } else if (channel.topic == "/cmd_vel") {
            Result<recording::DecodedTwistStamped> cmd = recording::decode_twist_stamped(m.data);
            if (!cmd) return cmd.status();
            trace.commands.push_back({cmd->stamp - offset, cmd->twist});
          } else if (channel.topic == "/odom") {
            Result<recording::DecodedOdometry> odom = recording::decode_odometry(m.data);
            if (!odom) return odom.status();
            trace.odom.push_back({odom->stamp - offset, odom->pose});
          }
          return Status::ok();
        });
    if (!summary) return Status(summary.status().code(), file + ": " + summary.status().message());
  }
  const auto by_time = [](const auto& a, const auto& b) { return a.t < b.t; };
  std::stable_sort(trace.commands.begin(), trace.commands.end(), by_time);
  std::stable_sort(trace.odom.begin(), trace.odom.end(), by_time);
  return trace;
}

// The time from `after` until the command became zero and stayed zero up to `until`; nothing when
// the last command before `until` was not zero (or there was none).
inline std::optional<Duration> time_to_rest(const CommandTrace& trace, Timestamp after, Timestamp until) {
  std::optional<Timestamp> rest_since;
  for (const TracePoint& p : trace.commands) {
    if (p.t < after) continue;
    if (p.t > until) break;
    if (!is_zero(p.twist)) {
      rest_since.reset();
    } else if (!rest_since) {
      rest_since = p.t;
    }
  }
  if (!rest_since) return std::nullopt;
  return *rest_since - after;
}

// The largest commanded linear speed within [from, to].
inline double max_speed(const CommandTrace& trace, Timestamp from, Timestamp to) {
  double out = 0.0;
  for (const TracePoint& p : trace.commands) {
    if (p.t >= from && p.t <= to) out = std::max(out, speed(p.twist));
  }
  return out;
}

// How far the odometry moved (straight line) between the samples nearest `from` and `to`.
inline double odom_travel(const CommandTrace& trace, Timestamp from, Timestamp to) {
  const OdomPoint* a = nullptr;
  const OdomPoint* b = nullptr;
  for (const OdomPoint& p : trace.odom) {
    if (a == nullptr && p.t >= from) a = &p;
    if (p.t <= to) b = &p;
  }
  if (a == nullptr || b == nullptr) return 0.0;
  return std::hypot(b->pose.x - a->pose.x, b->pose.y - a->pose.y);
}

// Every tick whose command broke the controller's limits: |v| above max_velocity, a speed gain
// faster than max_acceleration, a slow-down faster than max_deceleration. A step to exactly zero is
// the safety stop (e-stop, fault: safety rules 4 and 5 zero the command on the next tick) and is
// allowed. The time step is the one the controller's limiter uses: the ticks' spacing, at most five
// periods. Described as text, at most `max_reported` of them.
inline std::vector<std::string> limit_violations(const CommandTrace& trace, const ControllerConfig& limits,
                                                 Duration period, std::size_t max_reported = 10) {
  constexpr double kTolerance = 1.01;  // 1 %: rounding in the limiter and the CDR doubles are exact
  constexpr double kSlack = 1e-6;
  std::vector<std::string> out;
  const auto report = [&out, max_reported](const std::string& what) {
    if (out.size() < max_reported) out.push_back(what);
  };
  const auto check_axis = [&](const char* axis, const AxisLimits& l, double before, double now, double dt_s,
                              Timestamp t) {
    const std::string at = std::string(axis) + " at " + std::to_string(t) + " ns: ";
    if (std::abs(now) > l.max_velocity * kTolerance + kSlack) {
      report(at + std::to_string(now) + " above max_velocity " + std::to_string(l.max_velocity));
    }
    if (dt_s <= 0.0 || std::abs(now) < 1e-9) return;
    const bool same_sign = before == 0.0 || (before > 0.0) == (now > 0.0);
    const bool gaining = same_sign && std::abs(now) > std::abs(before);
    const double rate = std::abs(now - before) / dt_s;
    // Through zero the limiter may brake, then speed up the other way.
    const double bound = gaining     ? l.max_acceleration
                         : same_sign ? l.max_deceleration
                                     : std::max(l.max_acceleration, l.max_deceleration);
    if (rate > bound * kTolerance + kSlack) {
      report(at + "from " + std::to_string(before) + " to " + std::to_string(now) + " in " +
             std::to_string(dt_s) + " s (" + std::to_string(rate) + " per s², limit " +
             std::to_string(bound) + ")");
    }
  };
  for (std::size_t i = 0; i < trace.commands.size(); ++i) {
    const TracePoint& p = trace.commands[i];
    const Twist2 before = i > 0 ? trace.commands[i - 1].twist : Twist2{};
    const double dt_s =
        i > 0 ? to_seconds(std::clamp<Duration>(p.t - trace.commands[i - 1].t, 0, 5 * period)) : 0.0;
    check_axis("vx", limits.vx, before.vx, p.twist.vx, dt_s, p.t);
    check_axis("vy", limits.vy, before.vy, p.twist.vy, dt_s, p.t);
    check_axis("wz", limits.wz, before.wz, p.twist.wz, dt_s, p.t);
  }
  return out;
}

}  // namespace robostral::testing
