// SimScheduler: runs a Runtime's step functions in simulated time, in a fixed order at equal times,
// faster than real time and deterministic for a seed — the evaluator's and the tests' stand-in for
// the daemon's threads. The VLM's latency is modelled: a call started at t is answered at
// t + vlm_latency of simulated time (waiting in real time for the server if it has not answered yet),
// so the robot keeps moving on its current plan while the model thinks, as on a real robot. With
// call_latency set, a call is instead answered after the wall time the server really took (the
// evaluator's served VLM: `robostral-sim eval --vlm`).
#pragma once

#include <functional>

#include "core/time.hpp"
#include "daemon/runtime/runtime.hpp"

namespace robostral {

struct SimSchedulerConfig {
  Duration vlm_latency = seconds(1.5);
  Duration planner_poll = millis(10);  // how often the planner checks for work between calls
  Duration io_period = millis(20);
  Duration reply_wait_limit = seconds(30.0);  // real time to wait for a server past the modelled latency
  // Set: called right after a call has started; blocks until the server has answered (or the
  // transport gave up) and returns that call's wall time, which replaces vlm_latency for it.
  std::function<Duration()> call_latency;
};

class SimScheduler {
 public:
  SimScheduler(Runtime& runtime, ManualClock& clock, SimSchedulerConfig config = {});

  // Steps every thread in time order until simulated time `until`, or until done() (checked after
  // each io step) returns true. Returns the simulated time reached.
  Timestamp run_until(Timestamp until, const std::function<bool()>& done = {});

  // Called with the simulated time before each control step: the simulator advances the world.
  void set_before_control(std::function<void(Timestamp)> hook) { before_control_ = std::move(hook); }
  // Called with the simulated time after each io step: the io thread's parts (the DDS API) run here,
  // as DaemonIo runs them after Runtime::io_step.
  void set_after_io(std::function<void(Timestamp)> hook) { after_io_ = std::move(hook); }

 private:
  void planner_tick(Timestamp now);

  Runtime& runtime_;
  ManualClock& clock_;
  SimSchedulerConfig config_;
  std::function<void(Timestamp)> before_control_;
  std::function<void(Timestamp)> after_io_;
  Duration control_period_;
  Duration policy_period_;
  Duration camera_period_;
  Timestamp next_control_;
  Timestamp next_policy_;
  Timestamp next_camera_;
  Timestamp next_planner_;
  Timestamp next_io_;
};

}  // namespace robostral
