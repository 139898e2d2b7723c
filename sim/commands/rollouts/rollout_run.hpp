// One shard of `robostral-sim rollouts`: G rollouts of every episode the shard takes, each the
// teleport protocol with the served VLM sampled at the run's temperature (sim/vlm_run/), written as
// calls-KKKKK.jsonl, rollouts-KKKKK.jsonl, the frames sent and rollouts-KKKKK.json (the manifest),
// docs/rl.md "Rollout format". A group's lines are written once all its rollouts are done, with
// their rewards and group-relative advantages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "daemon/config/daemon_config.hpp"
#include "sim/commands/dataset/dataset_options.hpp"
#include "sim/world/episode.hpp"

namespace robostral::sim::rollouts {

struct RolloutRunOptions {
  std::string out;
  std::size_t group = 8;
  double temperature = 1.0;
  std::uint64_t seed = 1;
  int max_calls = 60;
  dataset::ShardSpec shard;
  DaemonConfig config;       // its planner section talks to the served VLM, at `temperature`
  std::string format;        // the answer format's name, for the records
  std::string command_line;  // for the manifest
};

struct RolloutCounts {
  std::size_t episodes = 0;
  std::size_t rollouts = 0;
  std::size_t calls = 0;
  std::size_t calls_with_logprobs = 0;
  std::size_t successes = 0;
  double reward_sum = 0.0;
};

// The episodes grouped by scene, the scenes in the order they first appear, each scene's episodes
// in their order (the order a trainer batches them in).
std::vector<Episode> ordered_by_scene(std::vector<Episode> episodes);

// Runs the shard's groups: episode e of `episodes` (in their order) when e % N == K.
Result<RolloutCounts> run_rollout_shard(const RolloutRunOptions& options,
                                        const std::vector<Episode>& episodes);

// "rollouts-KKKKK.jsonl", "calls-KKKKK.jsonl", "rollouts-KKKKK.json".
std::string rollouts_file_name(std::size_t shard);
std::string calls_file_name(std::size_t shard);
std::string manifest_file_name(std::size_t shard);

}  // namespace robostral::sim::rollouts
