// Runs one navigation episode of the simulator with the whole runtime ("full" mode of the
// evaluator): the rendered camera, the planner talking over loopback HTTP to the expert server, the
// policy at 10 Hz and the 100 Hz controller on the simulated robot's dynamics, with walls that stop
// the robot, all in simulated time through the same step functions the daemon runs. With a served
// VLM (served_vlm) the planner talks to config.planner.url instead, and each call is answered
// after the time the server really took.
#pragma once

#include <string>

#include "core/status.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/runtime/sim_scheduler.hpp"
#include "sim/expert_server/expert_server.hpp"
#include "sim/report/episode_result.hpp"
#include "sim/world/episode.hpp"

namespace robostral::sim {

struct EpisodeRunOptions {
  DaemonConfig config;           // platform.sim, controller, policy, planner output format, ...
  SimSchedulerConfig scheduler;  // VLM latency model
  ExpertFaults expert_faults;
  // config.planner names a served VLM (robostral-sim eval --vlm): no expert server, and each call
  // answered in simulated time after its wall time (sim/episode_run/measured_transport.hpp).
  bool served_vlm = false;
  double time_limit_s = 180.0;      // simulated time before the episode is cut off
  double trajectory_step_s = 0.1;   // spacing of the recorded trajectory points
  double max_displacement_m = 2.0;  // and, with nothing in view, never farther than this in one answer
  double reach_radius_fraction =
      1.2;  // the expert points only where a disc this much wider than the robot drives straight
  // The runtime's (planner's, policy's) field of view is the rendered camera's times (1 + fov_error):
  // wrong intrinsics. The scene is always rendered, and the expert answers, with the true camera.
  double fov_error = 0.0;
  // The diffusion deadline counts the wall time the policy computes (sim/episode_run/timed_policy.hpp);
  // false: compute is free in simulated time.
  bool policy_wall_time = true;
  RecordingConfig recording;  // enabled: the run is recorded (the recorder steps after each io step)
  std::string recording_name = "episode";
};

Result<EpisodeResult> run_episode_full(const Episode& episode, const EpisodeRunOptions& options);

}  // namespace robostral::sim
