// `robostral-sim rollouts`: the reinforcement-learning side of training a navigation VLM. For each
// episode (a file, or a number sampled across --scene's scenes; ordered by scene) it runs --group
// rollouts under the teleport protocol with a served VLM sampled at --temperature, and writes per
// VLM call the request as the planner built it, the sampled answer and its tokens' log-probabilities,
// and per rollout its final distance to the goal, reward −max(2, d), success flags and
// group-relative advantage (sim/commands/rollouts/, docs/rl.md "Rollout format"). --shard K/N as
// in the data sets.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/vlm_run/served_vlm.hpp"

namespace robostral::sim {

struct RolloutsOptions {
  ServedVlm vlm;                    // --vlm (required), --model, --format, --api-key-env
  std::string episodes;             // an episode file, or a count to sample
  std::string scene = "apartment";  // sampled episodes' scenes (as eval --scene)
  std::uint64_t seed = 1;           // the episode sampler's and every call's sampling seed
  std::size_t group = 8;
  double temperature = 1.0;
  std::string shard = "0/1";
  std::string out;
  std::string config_path;  // optional daemon config: its planner section (prompts, image, history, ...)
  int max_calls = 60;
};

CLI::App* add_rollouts_command(CLI::App& app, RolloutsOptions& options);

// What is wrong with the options (the exit code is then 2), or empty.
std::string rollouts_options_error(const RolloutsOptions& options);

// 0 when every group ran and was written, 1 when one could not be, 2 for bad options.
int run_rollouts(const RolloutsOptions& options);

}  // namespace robostral::sim
