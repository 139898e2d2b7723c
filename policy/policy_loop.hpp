// The policy thread's loop body: one non-blocking step(now) per 10 Hz tick. Reads the newest
// waypoint and base state from their mailboxes, keeps the odometry history, looks the frames up in
// the frame store, plans with the policy and publishes the chunk through the chunk mailbox. Late
// ticks (a gap of more than one and a half periods since the previous step) are counted. A policy
// that throws or plans a non-finite pose publishes nothing that tick; it is counted as a plan error. The
// daemon calls it on absolute deadlines (rt::PeriodicLoop); tests call it in simulated time.
#pragma once

#include <atomic>
#include <cstdint>

#include "core/action_chunk.hpp"
#include "core/base_state.hpp"
#include "core/frame_store.hpp"
#include "core/waypoint.hpp"
#include "policy/policy.hpp"
#include "rt/triple_buffer.hpp"

namespace robostral {

struct PolicyLoopCounters {
  std::uint64_t ticks = 0;
  std::uint64_t late_ticks = 0;        // periods missed between steps
  std::uint64_t published = 0;         // chunks written to the mailbox
  std::uint64_t waiting_for_base = 0;  // ticks with no base state yet (nothing published)
  std::uint64_t plan_errors = 0;       // ticks whose plan() failed, threw or gave a non-finite chunk
};

class PolicyLoop {
 public:
  // frames may be null (no camera: displacement waypoints only).
  PolicyLoop(Policy& policy, rt::TripleBuffer<Waypoint>& waypoints, rt::TripleBuffer<BaseState>& base_states,
             const FrameStore* frames, rt::TripleBuffer<ActionChunk>& chunks, Duration period);

  void step(Timestamp now);

  // An episode ended at `at` (cancel, e-stop, fault): from the next step on, a waypoint inferred on a
  // frame captured before then is planned as a rest, even one the planner hands over later (a VLM call
  // in flight when the episode ended). Any thread may call it.
  void end_episode(Timestamp at) { episode_ended_at_.store(at, std::memory_order_release); }

  const PolicyLoopCounters& counters() const { return counters_; }
  const OdometryHistory& history() const { return history_; }
  const Status& last_error() const { return last_error_; }
  // The newest published chunk and the odometry pose at its t0 (the chunk's origin in the odom frame).
  const ActionChunk& last_chunk() const { return chunk_; }
  const Pose2& last_chunk_origin() const { return base_.pose; }

 private:
  Policy& policy_;
  rt::TripleBuffer<Waypoint>& waypoints_;
  rt::TripleBuffer<BaseState>& base_states_;
  const FrameStore* frames_;
  rt::TripleBuffer<ActionChunk>& chunks_;
  Duration period_;
  Timestamp last_tick_ = 0;
  bool has_waypoint_ = false;
  bool has_base_ = false;
  Waypoint waypoint_;
  BaseState base_;
  OdometryHistory history_;
  ActionChunk chunk_;
  std::uint64_t seq_ = 0;
  PolicyLoopCounters counters_;
  Status last_error_;
  std::atomic<Timestamp> episode_ended_at_{0};
};

}  // namespace robostral
