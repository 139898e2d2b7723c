// SimEpisodePart: the io thread's side of the daemon's simulation mode. An instruction names one
// of the simulator's episodes: the robot is moved to the episode's start, and once a frame shows the
// new place the expert is given the goal and the runtime the instruction. While the episode runs it
// samples the true trajectory and the waypoints; when the episode ends (STOP and at rest, cancel,
// fault, time limit) it computes the metrics and writes the episode's JSON line and map.
// It also takes injected faults from /robostral/sim/fault (std_msgs/String), for the fault tests:
//   control_stall SECONDS | feedback_stop on|off | write_fail on|off | camera_freeze on|off |
//   camera_gone on|off | vlm_latency SECONDS | vlm_errors RATE | vlm_garbage RATE |
//   vlm_truncated RATE | vlm_down on|off | policy_nan on|off | policy_throw on|off | policy_late SECONDS
// (docs/faults.md says what the robot does under each).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "daemon/io/io_part.hpp"
#include "daemon/runtime/runtime.hpp"
#include "drivers/dds/dds_endpoint.hpp"
#include "sim/mode/sim_world.hpp"
#include "sim/report/episode_result.hpp"
#include "sim/report/episode_trace.hpp"

namespace robostral::sim {

class SimEpisodePart final : public IoPart {
 public:
  // participant may be null (no fault topic).
  SimEpisodePart(SimWorld& world, Runtime& runtime, dds::Participant* participant);

  // The daemon's instruction sink in simulation (io thread).
  Status instruct(const std::string& text);
  // One fault command as the fault topic carries it; the error says what was wrong with it.
  Status inject(const std::string& command);

  void step(Timestamp now) override;
  void stop(Timestamp now) override;
  std::vector<dds_entity_t> readers() const override;

  const std::vector<EpisodeResult>& results() const { return results_; }

 private:
  struct Running {
    const Episode* episode = nullptr;
    Timestamp started = 0;
    std::uint64_t finished_before = 0;        // the runtime's STOP count when it started
    planner::PlannerCounters planner_before;  // the planner's counters when it started
    planner::PlannerCounters planner_seen;    // and at the last step, for the failed calls' places
    std::uint64_t contacts_before = 0;
    EpisodeTrace trace{0, 0};
    EpisodeResult result;
  };

  void begin_when_ready(Timestamp now, const SimWorldState& state);
  void follow(Timestamp now, const SimWorldState& state);
  void finish(Timestamp now, const SimWorldState& state, const std::string& reason);
  void take_faults();

  SimWorld& world_;
  Runtime& runtime_;
  dds::Reader<dds::msg::String> faults_;
  SimWorldRequest request_;
  const Episode* pending_ = nullptr;  // teleported, waiting for a frame from the start
  Timestamp teleported_at_ = 0;
  std::optional<Running> running_;
  std::vector<EpisodeResult> results_;
  bool report_started_ = false;
};

}  // namespace robostral::sim
