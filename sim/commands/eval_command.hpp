// `robostral-sim eval`: the paper's evaluation in simulation. Episodes from a file or sampled with
// a seed; `teleport` moves the agent along the path finder's route to each predicted waypoint (the
// paper's protocol), `full` runs the whole runtime on the simulated robot in simulated time, with
// one policy or each of geometric and diffusion on the same episodes (--policy). Sampled episodes
// come from one scene or several (--scene a,generated:900-904), generated ones among them. Prints a summary
// table and writes the report of sim/report/episode_report.hpp into --out: one JSON line and one
// top-down map PNG per episode, mode and policy, the summary plot and the table. --vlm URL puts a
// served VLM (an OpenAI-compatible server) in the expert's place in both modes, sent exactly what
// the daemon's planner sends and read with its parser and validator (sim/vlm_run/).
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "sim/vlm_run/served_vlm.hpp"
#include "sim/world/episode.hpp"

namespace robostral::sim {

struct EvalOptions {
  std::string episodes;  // an episode file, or a count to sample
  // The scenes of sampled episodes, comma-separated (sim/world/scene_name.hpp): shipped names, scene
  // files, generated:S, generated:A-B. The episodes are split evenly across them.
  std::string scene = "apartment";
  std::uint64_t seed = 1;
  std::string mode = "full";  // teleport | full | both
  std::string policy;         // geometric | diffusion | both; empty: the configuration's policy.kind
  std::string model_path;  // the diffusion policy's model; empty: the configuration's, else the shipped one
  double fov_error = 0.0;  // the runtime's field of view is the rendered one's times (1 + fov_error)
  std::string policy_time = "wall";  // wall: the diffusion deadline counts compute time; simulated: free
  std::string config_path;           // optional daemon config (controller, policy, planner format, ...)
  std::string out_dir = "eval-out";
  double vlm_latency_s = 1.5;  // the expert's modelled latency; a served VLM's is its real one
  double time_limit_s = 180.0;
  int max_calls = 60;  // teleport mode: calls before an episode is cut off
  ServedVlm vlm;       // --vlm URL (--vlm-model, --format, --api-key-env): a served VLM instead of the expert
  std::string record_dir;  // full mode: record each episode (MCAP) into this folder
};

CLI::App* add_eval_command(CLI::App& app, EvalOptions& eval);

// What is wrong with the options (the exit code is then 2), or empty.
std::string eval_options_error(const EvalOptions& options);
// How many of `count` sampled episodes each of `scenes` scenes gets: count / scenes each, the first
// count % scenes one more.
std::vector<std::size_t> split_episodes(std::size_t count, std::size_t scenes);
// The episodes the run evaluates: the --episodes file's, or the count split across --scene's
// scenes, each scene's sampled with --seed, numbered 0, 1, ... over all of them in scene order.
Result<std::vector<Episode>> eval_episodes(const EvalOptions& options);
// The policies the full mode runs, in order: --policy's, or the configuration's kind without it.
std::vector<std::string> eval_policies(const std::string& policy_option, const std::string& configured_kind);

// The exit code: 0 when every episode ran, 1 when one could not be run or reported, 2 for bad options.
int run_eval(const EvalOptions& options);

}  // namespace robostral::sim
