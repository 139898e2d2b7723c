#include "sim/commands/eval_command.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <optional>

#include "daemon/config/daemon_config.hpp"
#include "planner/vlm_client.hpp"
#include "sim/episode_run/episode_runner.hpp"
#include "sim/expert/teleport_episode.hpp"
#include "sim/report/episode_report.hpp"
#include "sim/vlm_run/vlm_teleport_episode.hpp"
#include "sim/world/episode_sampler.hpp"
#include "sim/world/occupancy_grid.hpp"
#include "sim/world/scene_loader.hpp"
#include "sim/world/scene_name.hpp"

namespace robostral::sim {
namespace {

// `count` episodes sampled in the scene `name` with `seed`, numbered from `first_id`.
Result<std::vector<Episode>> sample_in_scene(const std::string& name, std::uint64_t seed, std::size_t count,
                                             std::uint64_t first_id) {
  Result<Scene> scene = load_named_scene(name);
  if (!scene) return scene.status();
  EpisodeSamplerOptions sampler;
  sampler.seed = seed;
  sampler.count = count;
  Result<std::vector<Episode>> episodes = sample_episodes(*scene, name, sampler);
  if (!episodes) return Status(episodes.status().code(), name + ": " + episodes.status().message());
  for (Episode& episode : *episodes) episode.id = first_id++;
  return episodes;
}

// What is wrong with --scene for `count` sampled episodes, or empty.
std::string scene_option_error(const std::string& scene_option, std::size_t count) {
  Result<std::vector<std::string>> scenes = parse_scene_list(scene_option);
  if (!scenes) return "--scene: " + scenes.status().message();
  if (count < scenes->size())
    return "--episodes " + std::to_string(count) + " is fewer than the " + std::to_string(scenes->size()) +
           " scenes of --scene: each scene needs an episode";
  return {};
}

// One policy's configuration for the full mode.
struct PolicyRun {
  DaemonConfig config;
  ModeResults results;
};

// The full mode's run options for one episode.
EpisodeRunOptions full_run(const EvalOptions& options, const DaemonConfig& config, const Episode& episode) {
  EpisodeRunOptions run;
  run.config = config;
  run.scheduler.vlm_latency = seconds(options.vlm_latency_s);
  run.time_limit_s = options.time_limit_s;
  run.fov_error = options.fov_error;
  run.policy_wall_time = options.policy_time == "wall";
  run.served_vlm = !options.vlm.url.empty();
  if (!options.record_dir.empty()) {  // one recording per episode and policy, for Foxglove and replay
    run.recording.enabled = true;
    run.recording.directory = options.record_dir;
    run.recording_name = "episode-" + std::to_string(episode.id) + "-" + config.policy.kind;
  }
  return run;
}

struct Failure {
  std::string step;  // "scene", "teleport", "full geometric", ...
  Status status;
};

// The teleport run of one episode: the expert's answers, or the served VLM's through the planner
// (`config`'s planner section, with --vlm applied).
Result<EpisodeResult> teleport_episode(const Scene& scene, const Episode& episode, const EvalOptions& options,
                                       const DaemonConfig& config) {
  if (options.vlm.url.empty()) {
    TeleportOptions teleport;
    teleport.max_calls = options.max_calls;
    Result<TeleportOutcome> outcome = run_teleport_episode(scene, episode, teleport);
    if (!outcome) return outcome.status();
    return to_episode_result(episode, *outcome);
  }
  Result<std::unique_ptr<planner::VlmClient>> client = planner::VlmClient::create(config.planner);
  if (!client) return client.status();
  VlmTeleportOptions vlm;
  vlm.planner = config.planner;
  vlm.camera = vlm_episode_camera(episode, config);
  vlm.max_calls = options.max_calls;
  return run_vlm_teleport_episode(scene, episode, vlm, **client);
}

// Runs one episode in the modes and policies asked for and reports each; nullopt when all went well.
std::optional<Failure> evaluate(const Episode& episode, const EvalOptions& options, ModeResults& teleport,
                                std::vector<PolicyRun>& policies) {
  const auto failed = [](const std::string& step, const Status& status) { return Failure{step, status}; };
  Result<Scene> scene = load_episode_scene(episode);
  if (!scene) return failed("scene", scene.status());
  // One path finder per episode serves the teleport run and both maps.
  const PathFinder finder(OccupancyGrid::build(*scene, episode.robot.radius_m));
  if (options.mode != "full") {
    Result<EpisodeResult> result = teleport_episode(*scene, episode, options, policies.front().config);
    if (!result) return failed("teleport", result.status());
    teleport.results.push_back(std::move(result).value());
    if (Status s = write_episode_report(options.out_dir, "teleport", teleport.results.back(), *scene, finder);
        !s)
      return failed("teleport", s);
  }
  if (options.mode == "teleport") return std::nullopt;
  for (PolicyRun& policy : policies) {  // the same episode with each policy
    const std::string step = "full " + policy.results.policy;
    Result<EpisodeResult> result = run_episode_full(episode, full_run(options, policy.config, episode));
    if (!result) return failed(step, result.status());
    policy.results.results.push_back(std::move(result).value());
    if (Status s =
            write_episode_report(options.out_dir, "full", policy.results.results.back(), *scene, finder);
        !s)
      return failed(step, s);
  }
  return std::nullopt;
}

// The configuration, with `kind` and --model over the file's (the defaults without --config), and
// the served VLM's options over its planner section.
Result<DaemonConfig> eval_config(const EvalOptions& options, const std::string& kind) {
  const PolicyOverrides overrides{kind, options.model_path};
  Result<DaemonConfig> config = options.config_path.empty()
                                    ? parse_config("{}", "(default configuration)", overrides)
                                    : load_config(options.config_path, overrides);
  if (config) apply_served_vlm(options.vlm, config->planner);
  return config;
}

// One configuration per policy the full mode runs.
Result<std::vector<PolicyRun>> policy_runs(const EvalOptions& options) {
  Result<DaemonConfig> configured = eval_config(options, "");
  if (!configured) return configured.status();
  std::vector<PolicyRun> runs;
  for (const std::string& kind : eval_policies(options.policy, configured->policy.kind)) {
    Result<DaemonConfig> config = eval_config(options, kind);
    if (!config) return config.status();
    runs.push_back({std::move(config).value(), ModeResults{"full", {}, kind}});
  }
  return runs;
}

}  // namespace

CLI::App* add_eval_command(CLI::App& app, EvalOptions& eval) {
  CLI::App* cmd =
      app.add_subcommand("eval", "Evaluate navigation in simulation (teleport and/or full runtime)");
  cmd->add_option("--episodes", eval.episodes,
                  "An episode file (JSON lines), or a number of episodes to sample")
      ->required();
  cmd->add_option("--scene", eval.scene,
                  "Scenes of sampled episodes, comma-separated, the episodes split evenly across them: "
                  "shipped names (apartment, office_corridor, connected_rooms), scene files, generated:S, "
                  "generated:A-B");
  cmd->add_option("--seed", eval.seed, "Seed of the episode sampler");
  cmd->add_option("--mode", eval.mode, "teleport, full or both");
  cmd->add_option("--policy", eval.policy,
                  "Full mode: geometric, diffusion or both (the same episodes with each); default: the "
                  "configuration's policy.kind");
  cmd->add_option(
      "--model", eval.model_path,
      "The diffusion policy's TorchScript model (default: the configuration's, else the shipped one)");
  cmd->add_option(
      "--fov-error", eval.fov_error,
      "Wrong intrinsics: the runtime (planner, policy) is told the rendered camera's field of view "
      "times (1 + this), e.g. 0.2; the scene is rendered with the true one");
  cmd->add_option("--policy-time", eval.policy_time,
                  "wall: the diffusion deadline counts this machine's compute time (as on the robot); "
                  "simulated: compute is free (deterministic)");
  cmd->add_option("--config", eval.config_path,
                  "Daemon configuration to evaluate (controller, policy, planner)");
  cmd->add_option("--out", eval.out_dir, "Folder for the per-episode results");
  cmd->add_option(
      "--vlm-latency", eval.vlm_latency_s,
      "The expert's modelled latency per call, seconds (full mode; a --vlm server's is its real one)");
  cmd->add_option("--time-limit", eval.time_limit_s,
                  "Full mode: simulated seconds before an episode is cut off");
  cmd->add_option("--max-calls", eval.max_calls, "Teleport mode: VLM calls before an episode is cut off");
  cmd->add_option("--vlm", eval.vlm.url,
                  "A served VLM in the expert's place (both modes): its OpenAI-compatible endpoint, "
                  "http://HOST:PORT[/v1[/chat/completions]]");
  cmd->add_option("--vlm-model", eval.vlm.model, "With --vlm: the model name sent (default: planner.model)");
  cmd->add_option("--format", eval.vlm.format,
                  "With --vlm: the model's answer format, native, molmo, molmo2, qwen2_5_vl, qwen2_vl or "
                  "qwen3_vl (default: planner.output.format)");
  cmd->add_option("--api-key-env", eval.vlm.api_key_env,
                  "With --vlm: the environment variable holding the server's API key");
  cmd->add_option(
      "--record", eval.record_dir,
      "Full mode: record each episode as MCAP files into this folder (see `robostral-nav replay`)");
  return cmd;
}

std::string eval_options_error(const EvalOptions& options) {
  if (options.mode != "teleport" && options.mode != "full" && options.mode != "both")
    return "--mode must be teleport, full or both, not '" + options.mode + "'";
  if (!options.policy.empty() && options.policy != "geometric" && options.policy != "diffusion" &&
      options.policy != "both")
    return "--policy must be geometric, diffusion or both, not '" + options.policy + "'";
  if (options.policy_time != "wall" && options.policy_time != "simulated")
    return "--policy-time must be wall or simulated, not '" + options.policy_time + "'";
  if (options.max_calls < 1) return "--max-calls must be at least 1";
  if (std::string error = served_vlm_error(options.vlm); !error.empty()) return error;
  if (!(options.fov_error > -0.9 && options.fov_error < 2.0))
    return "--fov-error must be a fraction between -0.9 and 2, not " + std::to_string(options.fov_error);
  if (const std::optional<std::size_t> count = episode_count(options.episodes))
    return scene_option_error(options.scene, *count);
  return {};
}

std::vector<std::size_t> split_episodes(std::size_t count, std::size_t scenes) {
  std::vector<std::size_t> shares(scenes, scenes == 0 ? 0 : count / scenes);
  for (std::size_t i = 0; i < scenes && i < count % scenes; ++i) ++shares[i];
  return shares;
}

Result<std::vector<Episode>> eval_episodes(const EvalOptions& options) {
  const std::optional<std::size_t> count = episode_count(options.episodes);
  if (!count) return read_episodes(options.episodes);
  Result<std::vector<std::string>> scenes = parse_scene_list(options.scene);
  if (!scenes) return scenes.status();
  const std::vector<std::size_t> shares = split_episodes(*count, scenes->size());
  std::vector<Episode> episodes;
  for (std::size_t i = 0; i < scenes->size(); ++i) {
    if (shares[i] == 0) continue;
    Result<std::vector<Episode>> sampled =
        sample_in_scene((*scenes)[i], options.seed, shares[i], episodes.size());
    if (!sampled) return sampled.status();
    episodes.insert(episodes.end(), sampled->begin(), sampled->end());
  }
  return episodes;
}

std::vector<std::string> eval_policies(const std::string& policy_option, const std::string& configured_kind) {
  if (policy_option == "both") return {"geometric", "diffusion"};
  if (!policy_option.empty()) return {policy_option};
  return {configured_kind};
}

int run_eval(const EvalOptions& options) {
  if (const std::string error = eval_options_error(options); !error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  Result<std::vector<PolicyRun>> policies = policy_runs(options);
  if (!policies) {
    std::fprintf(stderr, "%s\n", policies.status().message().c_str());
    return 2;
  }
  Result<std::vector<Episode>> episodes = eval_episodes(options);
  if (!episodes) {
    std::fprintf(stderr, "episodes: %s\n", episodes.status().message().c_str());
    return 2;
  }
  if (Status s = start_report(options.out_dir); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  // The runtime's per-episode state changes would drown the table, and with a served VLM so would
  // the planner's warning per rejected or failed call (episodes.jsonl counts them).
  spdlog::set_level(options.vlm.url.empty() ? spdlog::level::warn : spdlog::level::err);

  ModeResults teleport{"teleport", {}};
  for (const Episode& episode : *episodes) {
    if (const std::optional<Failure> failure = evaluate(episode, options, teleport, *policies)) {
      std::fprintf(stderr, "episode %llu (%s): %s\n", static_cast<unsigned long long>(episode.id),
                   failure->step.c_str(), failure->status.message().c_str());
      return 1;
    }
  }
  std::vector<ModeResults> runs;
  if (!teleport.results.empty()) runs.push_back(std::move(teleport));
  for (PolicyRun& policy : *policies)
    if (!policy.results.results.empty()) runs.push_back(std::move(policy.results));
  if (Status s = write_summary(options.out_dir, runs); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  return 0;
}

}  // namespace robostral::sim
