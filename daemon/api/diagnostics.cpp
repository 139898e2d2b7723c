#include "daemon/api/diagnostics.hpp"

#include <cstdio>

namespace robostral::api {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", value);
  return text;
}

std::string micros(std::int64_t ns) {
  return number(static_cast<double>(ns) / 1e3);
}

double rate(std::uint64_t now, std::uint64_t before, double window_s) {
  return window_s > 0.0 && now >= before ? static_cast<double>(now - before) / window_s : 0.0;
}

}  // namespace

DiagnosticsReport make_report(const DiagnosticsFigures& f, const std::string& hardware_id) {
  using R = DiagnosticsReport;
  R report;
  report.stamp = f.stamp;

  R::Status threads;
  threads.name = "robostral/threads";
  threads.hardware_id = hardware_id;
  threads.message = "state " + f.state + " (" + f.state_reason + "), control " + f.control_mode;
  threads.values = {{"control_hz", number(f.control_hz)},
                    {"policy_hz", number(f.policy_hz)},
                    {"planner_calls_hz", number(f.planner_calls_hz)},
                    {"camera_fps", number(f.camera_fps)},
                    {"io_hz", number(f.io_hz)},
                    {"window_s", number(f.window_s)},
                    {"state", f.state},
                    {"control_mode", f.control_mode}};
  if (f.control_hz <= 0.0) threads.level = R::kError;
  report.status.push_back(std::move(threads));

  R::Status latency;
  latency.name = "robostral/control_latency";
  latency.hardware_id = hardware_id;
  latency.message = "control wake-up p99 " + micros(f.control_wake.p99_ns) + " us";
  latency.values = {{"wake_p50_us", micros(f.control_wake.p50_ns)},
                    {"wake_p90_us", micros(f.control_wake.p90_ns)},
                    {"wake_p99_us", micros(f.control_wake.p99_ns)},
                    {"wake_p999_us", micros(f.control_wake.p999_ns)},
                    {"wake_max_us", micros(f.control_wake.max_ns)},
                    {"compute_p50_us", micros(f.control_compute.p50_ns)},
                    {"compute_p99_us", micros(f.control_compute.p99_ns)},
                    {"compute_max_us", micros(f.control_compute.max_ns)},
                    {"ticks", std::to_string(f.control_ticks)},
                    {"missed_deadlines", std::to_string(f.control_missed_deadlines)}};
  if (f.control_missed_deadlines > 0) latency.level = R::kWarn;
  report.status.push_back(std::move(latency));

  R::Status drops;
  drops.name = "robostral/drops";
  drops.hardware_id = hardware_id;
  drops.values = {{"telemetry_ring", std::to_string(f.telemetry_drops)},
                  {"policy_late_ticks", std::to_string(f.policy_late_ticks)},
                  {"camera_read_failures", std::to_string(f.camera_read_failures)},
                  {"planner_rejects", std::to_string(f.planner_rejects)},
                  {"planner_timeouts", std::to_string(f.planner_timeouts)},
                  {"planner_http_errors", std::to_string(f.planner_http_errors)},
                  {"planner_unavailable", std::to_string(f.planner_unavailable)},
                  {"api_rejects", std::to_string(f.api_rejects)}};
  const bool dropped = f.telemetry_drops > 0 || f.camera_read_failures > 0;
  drops.level = dropped ? R::kWarn : R::kOk;
  drops.message = dropped ? "data dropped" : "no drops";
  report.status.push_back(std::move(drops));

  R::Status faults;
  faults.name = "robostral/faults";
  faults.hardware_id = hardware_id;
  faults.values = {{"control_faults", std::to_string(f.control_faults)},
                   {"estops", std::to_string(f.estops)},
                   {"camera_faults", std::to_string(f.camera_faults)},
                   {"policy_plan_errors", std::to_string(f.policy_plan_errors)}};
  if (f.state == "fault") {
    faults.level = R::kError;
    faults.message = f.state_reason;
  } else if (f.state == "estop") {
    faults.level = R::kWarn;
    faults.message = f.state_reason;
  } else {
    faults.message = "no active fault";
  }
  report.status.push_back(std::move(faults));
  return report;
}

DiagnosticsCollector::DiagnosticsCollector() : wake_(50'000'000), compute_(20'000'000) {}

void DiagnosticsCollector::on_telemetry(const ControlTelemetry& record) {
  switch (record.kind) {
    case ControlTelemetry::Kind::kTick:
      ++ticks_;
      wake_.record(record.wake_latency_ns);
      compute_.record(record.compute_ns);
      if (record.missed_deadlines_in_a_row > 0) ++missed_;
      break;
    case ControlTelemetry::Kind::kTransition:
      if (record.mode != record.from && record.mode == ControlMode::kFault) ++faults_;
      if (record.mode != record.from && record.mode == ControlMode::kEstop) ++estops_;
      break;
    case ControlTelemetry::Kind::kChunkRejected: break;
  }
}

DiagnosticsFigures DiagnosticsCollector::figures(Timestamp now, Runtime& runtime,
                                                 const RejectCounters& rejects) {
  const RuntimeSnapshot& snap = runtime.snapshot();
  const planner::PlannerCounters planner = runtime.planner().counters();
  const std::uint64_t frames = runtime.frames().pushed();
  DiagnosticsFigures f;
  f.stamp = now;
  f.window_s = last_ != 0 ? to_seconds(now - last_) : 0.0;
  f.control_hz = rate(ticks_, last_ticks_, f.window_s);
  f.policy_hz = rate(snap.policy.ticks, last_policy_, f.window_s);
  f.planner_calls_hz = rate(planner.calls, last_planner_, f.window_s);
  f.camera_fps = rate(frames, last_frames_, f.window_s);
  f.io_hz = rate(io_steps_, last_io_, f.window_s);
  last_ = now;
  last_ticks_ = ticks_;
  last_policy_ = snap.policy.ticks;
  last_planner_ = planner.calls;
  last_frames_ = frames;
  last_io_ = io_steps_;

  f.control_wake = wake_.summary();
  f.control_compute = compute_.summary();
  f.control_ticks = ticks_;
  f.control_missed_deadlines = missed_;
  f.telemetry_drops = snap.telemetry_drops;
  f.policy_late_ticks = snap.policy.late_ticks;
  f.camera_read_failures = snap.camera.read_failures;
  f.planner_calls = planner.calls;
  f.planner_rejects = planner.total_rejects();
  f.planner_timeouts = planner.timeouts;
  f.planner_http_errors = planner.http_errors;
  f.planner_unavailable = planner.unavailable;
  f.control_faults = faults_;
  f.estops = estops_;
  f.camera_faults = snap.camera.faults;
  f.policy_plan_errors = snap.policy.plan_errors;
  f.state = std::string(to_string(runtime.state()));
  f.state_reason = runtime.state_reason();
  f.control_mode = std::string(to_string(snap.control_mode));
  f.api_rejects = rejects.total();
  return f;
}

}  // namespace robostral::api
