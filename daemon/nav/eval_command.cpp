#include "daemon/nav/eval_command.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

#include "daemon/config/daemon_config.hpp"
#include "daemon/sim/episode_report.hpp"
#include "daemon/sim/episode_runner.hpp"
#include "platforms/sim/expert/teleport_episode.hpp"
#include "platforms/sim/world/episode_sampler.hpp"
#include "platforms/sim/world/occupancy_grid.hpp"
#include "platforms/sim/world/scene_loader.hpp"

namespace robostral {
namespace {

Result<std::vector<sim::Episode>> episodes_of(const EvalOptions& options) {
  const std::optional<std::size_t> count = sim::episode_count(options.episodes);
  if (!count) return sim::read_episodes(options.episodes);
  Result<sim::Scene> scene = sim::load_shipped_scene(options.scene);
  if (!scene) return scene.status();
  sim::EpisodeSamplerOptions sampler;
  sampler.seed = options.seed;
  sampler.count = *count;
  return sim::sample_episodes(*scene, options.scene, sampler);
}

}  // namespace

int run_eval(const EvalOptions& options) {
  if (options.mode != "teleport" && options.mode != "full" && options.mode != "both") {
    std::fprintf(stderr, "--mode must be teleport, full or both, not '%s'\n", options.mode.c_str());
    return 2;
  }
  DaemonConfig config;
  if (!options.config_path.empty()) {
    Result<DaemonConfig> loaded = load_config(options.config_path);
    if (!loaded) {
      std::fprintf(stderr, "%s\n", loaded.status().message().c_str());
      return 2;
    }
    config = *loaded;
  }
  Result<std::vector<sim::Episode>> episodes = episodes_of(options);
  if (!episodes) {
    std::fprintf(stderr, "episodes: %s\n", episodes.status().message().c_str());
    return 2;
  }
  if (Status s = sim::start_report(options.out_dir); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  spdlog::set_level(spdlog::level::warn);  // the runtime's per-episode state changes would drown the table

  sim::ModeResults teleport{"teleport", {}};
  sim::ModeResults full{"full", {}};
  for (const sim::Episode& episode : *episodes) {
    const auto fail = [&episode](const char* mode, const Status& status) {
      std::fprintf(stderr, "episode %llu (%s): %s\n", static_cast<unsigned long long>(episode.id), mode,
                   status.message().c_str());
      return 1;
    };
    Result<sim::Scene> scene = sim::load_episode_scene(episode);
    if (!scene) return fail("scene", scene.status());
    // One path finder per episode serves the teleport run and both maps.
    const sim::PathFinder finder(sim::OccupancyGrid::build(*scene, episode.robot.radius_m));
    if (options.mode != "full") {
      Result<sim::TeleportOutcome> outcome = sim::run_teleport_episode(*scene, episode);
      if (!outcome) return fail("teleport", outcome.status());
      teleport.results.push_back(sim::to_episode_result(episode, *outcome));
      if (Status s =
              sim::write_episode_report(options.out_dir, "teleport", teleport.results.back(), *scene, finder);
          !s)
        return fail("teleport", s);
    }
    if (options.mode != "teleport") {
      sim::EpisodeRunOptions run;
      run.config = config;
      run.scheduler.vlm_latency = seconds(options.vlm_latency_s);
      run.time_limit_s = options.time_limit_s;
      if (!options.record_dir.empty()) {  // one recording per episode, for Foxglove and `replay`
        run.recording.enabled = true;
        run.recording.directory = options.record_dir;
        run.recording_name = "episode-" + std::to_string(episode.id);
      }
      Result<sim::EpisodeResult> result = sim::run_episode_full(episode, run);
      if (!result) return fail("full", result.status());
      full.results.push_back(std::move(result).value());
      if (Status s = sim::write_episode_report(options.out_dir, "full", full.results.back(), *scene, finder);
          !s)
        return fail("full", s);
    }
  }
  std::vector<sim::ModeResults> runs;
  if (!teleport.results.empty()) runs.push_back(std::move(teleport));
  if (!full.results.empty()) runs.push_back(std::move(full));
  if (Status s = sim::write_summary(options.out_dir, runs); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  return 0;
}

}  // namespace robostral
