#include "daemon/nav/episodes_command.hpp"

#include <cstdio>

#include "daemon/config/daemon_config.hpp"
#include "daemon/sim/sim_world.hpp"
#include "platforms/sim/world/episode_sampler.hpp"
#include "platforms/sim/world/scene_loader.hpp"

namespace robostral {
namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "robostral-nav episodes: %s\n", message.c_str());
  return 1;
}

}  // namespace

int run_episodes(const EpisodesOptions& options) {
  if (!options.list.empty()) {
    Result<std::vector<sim::Episode>> episodes = sim::read_episodes(options.list);
    if (!episodes) return fail(episodes.status().message());
    for (const sim::Episode& episode : *episodes) std::printf("%s\n", episode.instruction.c_str());
    return 0;
  }
  if (options.out.empty()) return fail("--out FILE (or --list FILE) is required");
  DaemonConfig config;
  if (!options.config_path.empty()) {
    Result<DaemonConfig> loaded = load_config(options.config_path);
    if (!loaded) return fail(loaded.status().message());
    config = *loaded;
  }
  Result<sim::Scene> scene = sim::load_named_scene(options.scene);
  if (!scene) return fail(scene.status().message());
  sim::EpisodeSamplerOptions sampler;
  sampler.seed = options.seed;
  sampler.count = options.count;
  sampler.randomise_robot = false;
  sampler.robot = sim::configured_robot(config);
  Result<std::vector<sim::Episode>> episodes = sim::sample_episodes(*scene, options.scene, sampler);
  if (!episodes) return fail(episodes.status().message());
  if (Status s = sim::write_episodes(options.out, *episodes); !s) return fail(s.message());
  std::printf("%zu episodes in %s written to %s\n", episodes->size(), options.scene.c_str(),
              options.out.c_str());
  return 0;
}

}  // namespace robostral
