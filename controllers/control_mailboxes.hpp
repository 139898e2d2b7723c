// What crosses threads into and out of the control loop (docs/architecture.md "Threads and
// hand-offs"): the latest action chunk and safety command in, the latest base state and a stream of
// telemetry records out. Plain structs, fixed size, so nothing allocates on the control thread.
#pragma once

#include <cstddef>
#include <cstdint>

#include "controllers/platform_interface.hpp"
#include "controllers/safety_supervisor.hpp"
#include "controllers/teleop_command.hpp"
#include "controllers/trajectory_reference.hpp"
#include "core/action_chunk.hpp"
#include "core/base_state.hpp"
#include "core/se2.hpp"
#include "core/time.hpp"
#include "rt/spsc_ring.hpp"
#include "rt/triple_buffer.hpp"

namespace robostral {

// Requests are counters, not flags: a latest-value mailbox may coalesce two writes, and counting
// makes sure an e-stop is never lost behind a later value. The writer (the io thread) increments a
// counter for each request and writes the whole struct; the loop acts on every counter that changed.
// When both changed in one tick the e-stop wins and the reset must be sent again.
struct SafetyCommand {
  std::uint64_t estop_requests = 0;
  std::uint64_t reset_requests = 0;
};

struct ControlTelemetry {
  enum class Kind : std::uint8_t {
    kTick,           // one per tick: the command sent and the state it came from
    kTransition,     // a mode change or safety event (reason, from, to)
    kChunkRejected,  // a chunk was not taken (verdict, chunk_seq)
  };
  Kind kind = Kind::kTick;
  Timestamp stamp = 0;
  std::uint64_t tick = 0;
  ControlMode mode = ControlMode::kInactive;
  // kTransition
  ControlMode from = ControlMode::kInactive;
  SafetyReason reason = SafetyReason::kNone;
  // kChunkRejected
  ChunkVerdict verdict = ChunkVerdict::kAccepted;
  std::uint64_t chunk_seq = 0;
  // kTick
  Twist2 command;        // body twist after limits and safety
  Twist2 measured;       // body twist from the platform's feedback
  Pose2 pose;            // odometry
  Pose2 tracking_error;  // the reference seen from the base (zero when not tracking)
  WheelSet wheels;       // wheel command (empty for twist-level platforms)
  std::uint64_t missed_deadlines_in_a_row = 0;
  // Timing for diagnostics, so the io thread never reads the loop's histograms across threads:
  // this tick's wake-up latency (wake - the deadline slept to) and the previous tick's compute time.
  std::int64_t wake_latency_ns = 0;
  std::int64_t compute_ns = 0;
};

// 10 s of ticks at 100 Hz: the io thread drains it at 50 Hz, so it only fills if that thread stalls.
inline constexpr std::size_t kControlTelemetryCapacity = 1024;

struct ControlMailboxes {
  rt::TripleBuffer<ActionChunk> chunks;                                 // policy → control
  rt::TripleBuffer<SafetyCommand> safety;                               // io → control
  rt::TripleBuffer<TeleopCommand> teleop;                               // io → control
  rt::TripleBuffer<BaseState> state;                                    // control → policy, io
  rt::SpscRing<ControlTelemetry, kControlTelemetryCapacity> telemetry;  // control → io
};

}  // namespace robostral
