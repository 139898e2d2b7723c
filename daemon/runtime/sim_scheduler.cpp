#include "daemon/runtime/sim_scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <utility>

namespace robostral {
namespace {

Duration period_of(double rate_hz) {
  return static_cast<Duration>(1e9 / rate_hz);
}

}  // namespace

SimScheduler::SimScheduler(Runtime& runtime, ManualClock& clock, SimSchedulerConfig config)
    : runtime_(runtime),
      clock_(clock),
      config_(std::move(config)),
      control_period_(period_of(runtime.config().rt.control.rate_hz)),
      policy_period_(period_of(runtime.config().rt.policy.rate_hz)),
      camera_period_(period_of(runtime.config().camera.fps)),
      next_control_(clock.now()),
      next_policy_(clock.now()),
      next_camera_(clock.now()),
      next_planner_(clock.now()),
      next_io_(clock.now()) {}

void SimScheduler::planner_tick(Timestamp now) {
  planner::Planner& planner = runtime_.planner();
  const bool was_in_flight = planner.call_in_flight();
  const std::uint64_t calls_before = planner.counters().calls;
  if (was_in_flight) {
    // The modelled latency has passed: the answer is due now. Wait (in real time) for the server.
    const auto give_up =
        std::chrono::steady_clock::now() + std::chrono::nanoseconds(config_.reply_wait_limit);
    runtime_.planner_step(now);
    while (planner.call_in_flight() && std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      runtime_.planner_step(now);
    }
  } else {
    runtime_.planner_step(now);
  }
  // A call that started on this step is answered after the modelled latency, or the real one.
  if (config_.call_latency && planner.counters().calls > calls_before) {
    next_planner_ = now + std::max(config_.call_latency(), millis(1));
    return;
  }
  next_planner_ = now + (planner.call_in_flight() ? config_.vlm_latency : config_.planner_poll);
}

Timestamp SimScheduler::run_until(Timestamp until, const std::function<bool()>& done) {
  for (;;) {
    const Timestamp t = std::min({next_camera_, next_planner_, next_policy_, next_control_, next_io_});
    if (t > until) break;
    clock_.set(t);
    if (t == next_camera_) {
      runtime_.camera_step(t);
      next_camera_ += camera_period_;
    }
    if (t == next_planner_) planner_tick(t);
    if (t == next_policy_) {
      runtime_.policy_step(t);
      next_policy_ += policy_period_;
    }
    if (t == next_control_) {
      if (before_control_) before_control_(t);
      runtime_.control_step(t);
      runtime_.reconnect_step();  // the daemon's reconnect thread, between two ticks
      next_control_ += control_period_;
    }
    if (t == next_io_) {
      runtime_.io_step(t);
      if (after_io_) after_io_(t);
      next_io_ += config_.io_period;
      if (done && done()) return t;
    }
  }
  clock_.set(until);
  return until;
}

}  // namespace robostral
