// The daemon's diagnostics in one place: per-thread rates, control latency percentiles, drops and
// faults (DiagnosticsFigures), collected on the io thread from the control telemetry and the
// runtime's snapshot (DiagnosticsCollector), and laid out as a diagnostic_msgs/DiagnosticArray in
// plain C++ types (DiagnosticsReport), which the DDS API publishes on /diagnostics and a recorder
// can write as it is. `robostral-nav top` reads the same layout back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "controllers/control_mailboxes.hpp"
#include "core/time.hpp"
#include "daemon/api/command_checks.hpp"
#include "daemon/runtime/runtime.hpp"
#include "rt/latency_histogram.hpp"

namespace robostral::api {

struct DiagnosticsFigures {
  Timestamp stamp = 0;
  double window_s = 0.0;  // the rates below are over this much time
  // Per-thread rates (Hz).
  double control_hz = 0.0;
  double policy_hz = 0.0;
  double planner_calls_hz = 0.0;
  double camera_fps = 0.0;
  double io_hz = 0.0;
  // Control loop timing since start (wake-up latency; compute time of a tick).
  rt::LatencySummary control_wake;
  rt::LatencySummary control_compute;
  std::uint64_t control_ticks = 0;
  std::uint64_t control_missed_deadlines = 0;  // ticks that came after at least one skipped period
  // Drops.
  std::uint64_t telemetry_drops = 0;  // control → io ring overflows
  std::uint64_t policy_late_ticks = 0;
  std::uint64_t camera_read_failures = 0;
  // Planner.
  std::uint64_t planner_calls = 0;
  std::uint64_t planner_rejects = 0;
  std::uint64_t planner_timeouts = 0;
  std::uint64_t planner_http_errors = 0;
  std::uint64_t planner_unavailable = 0;
  // Faults.
  std::uint64_t control_faults = 0;  // transitions into the fault mode
  std::uint64_t estops = 0;          // transitions into the e-stop mode
  std::uint64_t camera_faults = 0;
  std::uint64_t policy_plan_errors = 0;
  std::string state;         // lifecycle state
  std::string state_reason;  // why
  std::string control_mode;
  std::uint64_t api_rejects = 0;
};

// diagnostic_msgs/DiagnosticArray in C++ types.
struct DiagnosticsReport {
  enum Level : std::uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };
  struct KeyValue {
    std::string key;
    std::string value;
  };
  struct Status {
    std::uint8_t level = kOk;
    std::string name;
    std::string message;
    std::string hardware_id;
    std::vector<KeyValue> values;
  };
  Timestamp stamp = 0;
  std::vector<Status> status;
};

// Four statuses: "robostral/threads" (rates), "robostral/control_latency" (percentiles in µs),
// "robostral/drops" and "robostral/faults", each value a plain number as text.
DiagnosticsReport make_report(const DiagnosticsFigures& figures, const std::string& hardware_id);

// io thread only: feed it every control telemetry record and every io step; figures() gives the
// rates since its previous call.
class DiagnosticsCollector {
 public:
  DiagnosticsCollector();
  void on_telemetry(const ControlTelemetry& record);
  void on_io_step() { ++io_steps_; }
  DiagnosticsFigures figures(Timestamp now, Runtime& runtime, const RejectCounters& rejects);

 private:
  rt::LatencyHistogram wake_;
  rt::LatencyHistogram compute_;
  std::uint64_t ticks_ = 0;
  std::uint64_t missed_ = 0;
  std::uint64_t faults_ = 0;
  std::uint64_t estops_ = 0;
  std::uint64_t io_steps_ = 0;
  // The counts at the previous figures() call.
  Timestamp last_ = 0;
  std::uint64_t last_ticks_ = 0;
  std::uint64_t last_policy_ = 0;
  std::uint64_t last_planner_ = 0;
  std::uint64_t last_frames_ = 0;
  std::uint64_t last_io_ = 0;
};

}  // namespace robostral::api
