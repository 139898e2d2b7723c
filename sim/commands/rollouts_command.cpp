#include "sim/commands/rollouts_command.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <sstream>

#include "daemon/config/daemon_config.hpp"
#include "sim/commands/eval_command.hpp"
#include "sim/commands/rollouts/rollout_run.hpp"

namespace robostral::sim {
namespace {

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "robostral-sim rollouts: %s\n", message.c_str());
  return code;
}

std::string command_line(const RolloutsOptions& o) {
  std::ostringstream s;
  s << "robostral-sim rollouts --vlm " << o.vlm.url << " --episodes " << o.episodes << " --scene " << o.scene
    << " --seed " << o.seed << " --group " << o.group << " --temperature " << o.temperature << " --shard "
    << o.shard << " --max-calls " << o.max_calls << " --out " << o.out;
  if (!o.vlm.model.empty()) s << " --model " << o.vlm.model;
  if (!o.vlm.format.empty()) s << " --format " << o.vlm.format;
  if (!o.vlm.api_key_env.empty()) s << " --api-key-env " << o.vlm.api_key_env;
  if (!o.config_path.empty()) s << " --config " << o.config_path;
  return s.str();
}

}  // namespace

CLI::App* add_rollouts_command(CLI::App& app, RolloutsOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "rollouts", "Rollout groups of a served VLM under the teleport protocol, for reinforcement learning");
  cmd->add_option("--vlm", o.vlm.url,
                  "The served VLM: its OpenAI-compatible endpoint, http://HOST:PORT[/v1[/chat/completions]]")
      ->required();
  cmd->add_option("--episodes", o.episodes, "An episode file (JSON lines), or a number of episodes to sample")
      ->required();
  cmd->add_option("--group", o.group, "Rollouts per episode (G)")->required();
  cmd->add_option("--temperature", o.temperature, "Sampling temperature sent with every call")->required();
  cmd->add_option("--out", o.out, "Folder to write the rollouts into")->required();
  cmd->add_option(
      "--scene", o.scene,
      "Scenes of sampled episodes, comma-separated (as eval --scene): shipped names, scene files, "
      "generated:S, generated:A-B");
  cmd->add_option("--seed", o.seed, "Seed of the episode sampler and of every call's sampling seed");
  cmd->add_option("--shard", o.shard,
                  "K/N: run shard K of N (the episodes e, in scene order, with e % N == K)");
  cmd->add_option("--model,--vlm-model", o.vlm.model, "The model name sent (default: planner.model)");
  cmd->add_option("--format", o.vlm.format,
                  "The model's answer format: native, molmo, molmo2, qwen2_5_vl, qwen2_vl or qwen3_vl "
                  "(default: planner.output.format)");
  cmd->add_option("--api-key-env", o.vlm.api_key_env,
                  "The environment variable holding the server's API key");
  cmd->add_option(
      "--config", o.config_path,
      "Daemon configuration whose planner section is used (prompts, image size, history, time-out)");
  cmd->add_option("--max-calls", o.max_calls, "VLM calls before a rollout is cut off");
  return cmd;
}

std::string rollouts_options_error(const RolloutsOptions& o) {
  if (o.vlm.url.empty()) return "--vlm URL is required";
  if (std::string error = served_vlm_error(o.vlm); !error.empty()) return error;
  if (o.out.empty()) return "--out DIR is required";
  if (o.group < 1 || o.group > 1000) return "--group must be 1 to 1000";
  if (!(o.temperature >= 0.0 && o.temperature <= 2.0))
    return "--temperature must be 0 to 2 (planner.temperature's range)";
  if (o.max_calls < 1) return "--max-calls must be at least 1";
  if (Result<dataset::ShardSpec> shard = dataset::parse_shard(o.shard); !shard)
    return shard.status().message();
  EvalOptions eval;
  eval.episodes = o.episodes;
  eval.scene = o.scene;
  return eval_options_error(eval);
}

int run_rollouts(const RolloutsOptions& o) {
  if (const std::string error = rollouts_options_error(o); !error.empty()) return fail(error, 2);
  EvalOptions eval;  // the episodes are chosen as eval chooses them
  eval.episodes = o.episodes;
  eval.scene = o.scene;
  eval.seed = o.seed;
  Result<std::vector<Episode>> episodes = eval_episodes(eval);
  if (!episodes) return fail("episodes: " + episodes.status().message(), 2);
  Result<DaemonConfig> config =
      o.config_path.empty() ? parse_config("{}", "(default configuration)") : load_config(o.config_path);
  if (!config) return fail(config.status().message(), 2);

  rollouts::RolloutRunOptions run;
  run.out = o.out;
  run.group = o.group;
  run.temperature = o.temperature;
  run.seed = o.seed;
  run.max_calls = o.max_calls;
  run.shard = *dataset::parse_shard(o.shard);
  run.config = std::move(config).value();
  apply_served_vlm(o.vlm, run.config.planner);
  run.config.planner.temperature = o.temperature;
  run.format = std::string(output_format_name(run.config.planner.output_format));
  run.command_line = command_line(o);
  spdlog::set_level(spdlog::level::err);

  const auto start = std::chrono::steady_clock::now();
  Result<rollouts::RolloutCounts> counts =
      rollouts::run_rollout_shard(run, rollouts::ordered_by_scene(std::move(episodes).value()));
  if (!counts) return fail(counts.status().message(), 1);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(std::max<std::size_t>(counts->rollouts, 1));
  std::printf(
      "%zu rollouts of %zu episodes (group %zu, shard %zu/%zu) in %s: %zu VLM calls (%zu with "
      "log-probabilities), "
      "mean reward %.3f, success rate %.2f, %.1f s\n",
      counts->rollouts, counts->episodes, o.group, run.shard.index, run.shard.count, o.out.c_str(),
      counts->calls, counts->calls_with_logprobs, counts->reward_sum / n,
      static_cast<double>(counts->successes) / n, seconds);
  return 0;
}

}  // namespace robostral::sim
