// The policy loop body (policy/policy_loop.hpp).
#include "policy/policy_loop.hpp"

#include <cmath>
#include <exception>
#include <string>

namespace robostral {
namespace {

bool finite_poses(const ActionChunk& chunk) {
  for (std::size_t i = 0; i < chunk.count && i < ActionChunk::kMaxPoses; ++i) {
    const Pose2& p = chunk.poses[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) return false;
  }
  return true;
}

}  // namespace

PolicyLoop::PolicyLoop(Policy& policy, rt::TripleBuffer<Waypoint>& waypoints,
                       rt::TripleBuffer<BaseState>& base_states, const FrameStore* frames,
                       rt::TripleBuffer<ActionChunk>& chunks, Duration period)
    : policy_(policy),
      waypoints_(waypoints),
      base_states_(base_states),
      frames_(frames),
      chunks_(chunks),
      period_(period > 0 ? period : 1) {}

void PolicyLoop::step(Timestamp now) {
  if (counters_.ticks > 0 && now - last_tick_ > period_ + period_ / 2) {
    counters_.late_ticks += static_cast<std::uint64_t>((now - last_tick_ - period_ / 2) / period_);
  }
  ++counters_.ticks;
  last_tick_ = now;

  if (waypoints_.read(waypoint_)) has_waypoint_ = true;
  if (base_states_.read(base_)) {
    has_base_ = true;
    history_.push(base_.stamp, base_.pose);
  }
  if (!has_base_) {
    ++counters_.waiting_for_base;
    return;
  }

  PolicyInput input;
  input.now = now;
  // A waypoint from before the end of its episode plans a rest (nullptr), as a STOP would.
  const bool current =
      has_waypoint_ && waypoint_.context_time >= episode_ended_at_.load(std::memory_order_acquire);
  input.waypoint = current ? &waypoint_ : nullptr;
  input.base = base_;
  input.history = &history_;
  if (frames_ != nullptr) {
    input.current_frame = frames_->latest();
    if (current) input.context_frame = frames_->find(waypoint_.context_frame_id);
  }

  chunk_.count = 0;
  Status s;
  try {
    s = policy_.plan(input, chunk_);
  } catch (const std::exception& e) {
    // The policy thread survives a throwing policy: nothing is published, the chunk being tracked
    // runs out and the controller brakes (safety rule 2).
    s = Status(StatusCode::kInternal, std::string("the policy threw: ") + e.what());
    chunk_.count = 0;
  } catch (...) {
    s = Status(StatusCode::kInternal, "the policy threw a non-standard exception");
    chunk_.count = 0;
  }
  if (!finite_poses(chunk_)) {
    if (s) s = Status(StatusCode::kOutOfRange, "the policy's chunk has a non-finite pose: not published");
    chunk_.count = 0;
  }
  if (!s) {
    ++counters_.plan_errors;
    last_error_ = std::move(s);
  }
  // A policy that filled the chunk despite an error (FallbackPolicy's stop chunk) still publishes.
  if (chunk_.count == 0) return;
  chunk_.seq = ++seq_;
  chunk_.waypoint_seq = has_waypoint_ ? waypoint_.seq : 0;
  chunks_.write(chunk_);
  ++counters_.published;
}

}  // namespace robostral
