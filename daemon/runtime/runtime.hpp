// Runtime: the object graph of one robot — camera, planner, policy and control loop, and the
// mailboxes between them — with one non-blocking step(now) per thread of docs/architecture.md.
// The daemon calls each step from its own thread on absolute deadlines; the evaluator and the tests
// call the very same steps from a deterministic scheduler in simulated time. One code path, two clocks.
//
// Threads: each *_step belongs to its thread; the commands (instruct, cancel, estop, release) and
// the observers belong to the io thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "controllers/control_loop.hpp"
#include "controllers/control_mailboxes.hpp"
#include "core/frame_store.hpp"
#include "core/status.hpp"
#include "core/time.hpp"
#include "core/waypoint.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/lifecycle/lifecycle.hpp"
#include "drivers/camera/camera.hpp"
#include "drivers/camera/camera_loop.hpp"
#include "planner/chat_transport.hpp"
#include "planner/planner.hpp"
#include "policy/policy.hpp"
#include "policy/policy_loop.hpp"
#include "rt/triple_buffer.hpp"

namespace robostral {

// What the configuration chose; built by make_runtime_parts() or by a test.
struct RuntimeParts {
  std::unique_ptr<Platform> platform;
  std::unique_ptr<Camera> camera;  // null when frames are pushed into frames() by someone else
  std::unique_ptr<planner::ChatTransport> transport;
  std::unique_ptr<Policy> policy;
};

// A chunk the policy published, with its origin in the odometry frame (for /robostral/plan).
struct PlannedChunk {
  ActionChunk chunk;
  Pose2 origin;  // odometry pose at chunk.t0
};

// The io thread's view of the robot, refreshed by io_step from the control telemetry.
struct RuntimeSnapshot {
  Timestamp stamp = 0;  // of the newest control tick seen
  std::uint64_t control_ticks = 0;
  ControlMode control_mode = ControlMode::kInactive;
  Pose2 pose;      // odometry
  Twist2 command;  // body command sent on that tick
  Twist2 measured;
  std::uint64_t missed_deadlines_in_a_row = 0;
  std::uint64_t telemetry_drops = 0;
  std::string instruction;              // of the current or last episode
  std::optional<Waypoint> waypoint;     // the newest accepted waypoint
  std::optional<PlannedChunk> plan;     // the newest chunk (plan->chunk.seq tells a new one)
  std::uint64_t episodes_finished = 0;  // ended by the VLM's STOP
  // For diagnostics: the policy's and camera's counters as their threads last published them.
  PolicyLoopCounters policy;
  CameraCounters camera;
};

class Runtime {
 public:
  // clock stamps camera frames at capture: the monotonic clock in the daemon, a simulated one in tests.
  Runtime(const DaemonConfig& config, RuntimeParts parts, const Clock& clock,
          Lifecycle::Observer on_transition = {});
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // unconfigured → inactive → active: opens the platform and enables the motors.
  Status start(Timestamp now);
  // → inactive → finalized: zero command, motors disabled, planner stopped.
  Status stop(Timestamp now);

  void camera_step(Timestamp now);
  void planner_step(Timestamp now);
  void policy_step(Timestamp now);
  void control_step(Timestamp now);
  // The platform's reconnection after a fault, which a control step asked for (ControlLoop::
  // reconnect_once): on its own thread in the daemon, after control_step in the simulation.
  void reconnect_step();
  void io_step(Timestamp now);

  // Commands, taken by the threads at their next step.
  Status instruct(const std::string& text);  // starts an episode (a running one is replaced)
  void cancel();                             // ends the episode and brings the robot to rest
  void estop();                              // zero command on the next control tick, latched
  // Releases one latch: a fault first (once the platform is reachable again), then an e-stop, so an
  // e-stop engaged during a fault needs a release of its own.
  void release();
  // Manual driving: overrides the plan while calls keep coming (controller.teleop_timeout_s), through
  // the limits and the safety supervisor; ignored in e-stop and fault.
  void teleop(const Twist2& twist);

  // Called on the io thread for every control telemetry record io_step drains (every tick, every
  // transition); register before the io thread starts.
  using TelemetryObserver = std::function<void(const ControlTelemetry&)>;
  void add_telemetry_observer(TelemetryObserver observer) {
    telemetry_observers_.push_back(std::move(observer));
  }

  LifecycleState state() const { return lifecycle_.state(); }
  // Why the runtime is in its state ("fault: feedback_timeout", "arrived: ...").
  const std::string& state_reason() const { return lifecycle_.reason(); }
  const RuntimeSnapshot& snapshot() const { return snapshot_; }
  // The control thread ticks and meets its deadlines: the condition for the systemd watchdog.
  bool control_healthy(Timestamp now) const;

  // Parts, for the threads that drive them and for tests.
  FrameStore& frames() { return frames_; }
  Platform& platform() { return *parts_.platform; }
  ControlLoop& control() { return control_; }
  planner::Planner& planner() { return planner_; }
  PolicyLoop& policy_loop() { return policy_loop_; }
  CameraLoop* camera_loop() { return camera_loop_.get(); }
  ControlMailboxes& mailboxes() { return mailboxes_; }
  const DaemonConfig& config() const { return config_; }
  // The clock the runtime's times are on (monotonic in the daemon, simulated in tests).
  const Clock& clock() const { return clock_; }

 private:
  void forward_waypoints();
  void drain_telemetry();
  void log_policy_errors(Timestamp now);
  void latch_estop_at_start();
  std::string estop_reason(ControlMode from, SafetyReason reason);
  void follow_control_mode(ControlMode from, ControlMode mode, SafetyReason reason);
  void transition(LifecycleState to, const std::string& reason);

  DaemonConfig config_;
  const Clock& clock_;
  RuntimeParts parts_;
  FrameStore frames_;
  ControlMailboxes mailboxes_;
  rt::TripleBuffer<Waypoint> planner_out_;       // planner → planner_step (same thread)
  rt::TripleBuffer<Waypoint> policy_waypoints_;  // planner thread → policy
  rt::TripleBuffer<Waypoint> io_waypoints_;      // planner thread → io
  rt::TripleBuffer<PlannedChunk> io_plans_;      // policy thread → io

  // For diagnostics: policy thread → io, camera thread → io.
  rt::TripleBuffer<PolicyLoopCounters> io_policy_counters_;
  rt::TripleBuffer<CameraCounters> io_camera_counters_;
  rt::TripleBuffer<Status> io_policy_error_;  // policy thread → io: the newest plan error, to log
  rt::TripleBuffer<Status> io_camera_fault_;  // camera thread → io: why the camera entered its fault
  std::unique_ptr<CameraLoop> camera_loop_;
  planner::Planner planner_;
  PolicyLoop policy_loop_;
  ControlLoop control_;
  Lifecycle lifecycle_;

  // io → planner thread.
  std::mutex commands_mutex_;
  std::optional<std::string> pending_instruction_;
  bool pending_cancel_ = false;
  // planner thread state.
  std::uint64_t stop_waypoint_seq_ = 1'000'000'000;  // seqs of the STOP waypoints a cancel injects
  std::atomic<std::uint64_t> episodes_stopped_{0};   // STOP answers seen (planner → io)
  // io thread state.
  SafetyCommand safety_;
  TeleopCommand teleop_;
  RuntimeSnapshot snapshot_;
  std::vector<TelemetryObserver> telemetry_observers_;
  std::uint64_t stops_seen_ = 0;
  std::uint64_t policy_errors_logged_ = 0;  // plan errors counted when the last one was logged
  Timestamp policy_error_logged_at_ = 0;
  bool stop_pending_idle_ = false;
  bool estop_latched_at_start_ = false;  // the next e-stop transition is safety.start_latched's
};

}  // namespace robostral
