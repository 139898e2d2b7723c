// Runs one navigation episode of the simulator with the whole runtime ("full" mode of the
// evaluator): the rendered camera, the planner talking over loopback HTTP to the expert server, the
// policy at 10 Hz and the 100 Hz controller on the simulated robot's dynamics, with walls that stop
// the robot, all in simulated time through the same step functions the daemon runs.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/runtime/sim_scheduler.hpp"
#include "daemon/sim/expert_server.hpp"
#include "platforms/sim/world/episode.hpp"
#include "platforms/sim/world/navigation_metrics.hpp"

namespace robostral::sim {

struct EpisodeRunOptions {
  DaemonConfig config;           // platform.sim, controller, policy, planner output format, ...
  SimSchedulerConfig scheduler;  // VLM latency model
  ExpertFaults expert_faults;
  double time_limit_s = 180.0;      // simulated time before the episode is cut off
  double trajectory_step_s = 0.1;   // spacing of the recorded trajectory points
  double max_displacement_m = 2.0;  // and, with nothing in view, never farther than this in one answer
  double reach_radius_fraction =
      1.2;  // the expert points only where a disc this much wider than the robot drives straight
  RecordingConfig recording;  // enabled: the run is recorded (the recorder steps after each io step)
  std::string recording_name = "episode";
};

struct EpisodeResult {
  Episode episode;
  EpisodeMetrics metrics;
  std::vector<Eigen::Vector2d> trajectory;  // scene frame
  std::vector<Eigen::Vector2d> waypoints;   // the expert's targets, scene frame
  std::string stop_reason;                  // "stop" (the VLM said STOP), "timeout", "fault: ..."
  std::uint64_t vlm_calls = 0;
  std::uint64_t collisions = 0;
  double time_s = 0.0;  // simulated

  std::vector<std::string> recording_files;              // with options.recording.enabled
  std::map<std::string, std::uint64_t> recorded_counts;  // messages the recorder wrote, per topic
  std::uint64_t recording_errors = 0;
};

Result<EpisodeResult> run_episode_full(const Episode& episode, const EpisodeRunOptions& options);

}  // namespace robostral::sim
