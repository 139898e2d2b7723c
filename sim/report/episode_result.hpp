// EpisodeResult: what one simulated episode came to, whichever ran it (the evaluator's teleport or
// full mode, the daemon's simulation mode): the episode, its metrics, the true trajectory and the
// expert's waypoints in the scene frame, why it stopped, what became of its VLM calls, and what the
// recorder wrote of it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/report/vlm_calls.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/navigation_metrics.hpp"

namespace robostral::sim {

// What the policy did in a full-mode episode: with the diffusion policy, how many chunks it made and
// why the geometric fallback planned the others (policy/fallback_policy.hpp's counters).
struct PolicyFigures {
  std::uint64_t chunks = 0;            // plans
  std::uint64_t primary_chunks = 0;    // made by the diffusion policy
  std::uint64_t fallback_late = 0;     // past policy.diffusion.deadline_s
  std::uint64_t fallback_invalid = 0;  // not finite, or beyond the limits
  std::uint64_t fallback_other = 0;    // a thrown error, a missing frame or odometry
  double compute_mean_ms = 0.0;        // wall time per plan, this machine
  double compute_max_ms = 0.0;
  std::string last_fallback_reason;  // why the diffusion policy was last passed over

  std::uint64_t fallbacks() const { return fallback_late + fallback_invalid + fallback_other; }
};

struct EpisodeResult {
  Episode episode;
  EpisodeMetrics metrics;
  std::vector<Eigen::Vector2d> trajectory;  // scene frame
  std::vector<Eigen::Vector2d> waypoints;   // the expert's targets, scene frame
  std::string stop_reason;                  // "stop" (the VLM said STOP), "timeout", "fault: ..."
  std::uint64_t vlm_calls = 0;
  VlmCalls vlm;  // the calls' outcomes by kind and reason, and where the rejected and failed ones were
  std::uint64_t collisions = 0;
  double time_s = 0.0;  // simulated

  std::string policy;  // full runs: "geometric" or "diffusion"; empty for teleport
  PolicyFigures policy_figures;
  // Full runs: the horizontal field of view the scene was rendered with and the one the runtime was
  // told (they differ by robostral-sim eval's --fov-error); 0 when not known.
  double rendered_hfov_deg = 0.0;
  double runtime_hfov_deg = 0.0;

  std::vector<std::string> recording_files;              // when the run was recorded
  std::map<std::string, std::uint64_t> recorded_counts;  // messages the recorder wrote, per topic
  std::uint64_t recording_errors = 0;
};

}  // namespace robostral::sim
