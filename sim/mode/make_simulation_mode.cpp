// The daemon's simulation mode behind its seam (daemon/simulation/simulation_mode.hpp): a SimWorld
// around the runtime and a SimEpisodePart on the io thread.
#include <spdlog/spdlog.h>

#include "daemon/simulation/simulation_mode.hpp"
#include "sim/mode/sim_episode_part.hpp"
#include "sim/mode/sim_world.hpp"

namespace robostral {
namespace {

class WorldSimulation final : public SimulationMode {
 public:
  explicit WorldSimulation(std::unique_ptr<sim::SimWorld> world) : world_(std::move(world)) {}

  std::unique_ptr<Platform> take_platform() override { return world_->take_platform(); }
  std::unique_ptr<Camera> take_camera() override { return world_->take_camera(); }
  std::unique_ptr<Policy> wrap_policy(std::unique_ptr<Policy> policy) override {
    return world_->wrap_policy(std::move(policy));
  }
  SimulationIo make_io(Runtime& runtime, dds::Participant* participant) override {
    auto episodes = std::make_unique<sim::SimEpisodePart>(*world_, runtime, participant);
    SimulationIo io;
    io.instruct = [part = episodes.get()](const std::string& text) { return part->instruct(text); };
    io.part = std::move(episodes);
    return io;
  }

 private:
  std::unique_ptr<sim::SimWorld> world_;
};

}  // namespace

std::string simulation_unavailable_reason() {
  return "";
}

Result<std::unique_ptr<SimulationMode>> make_simulation_mode(DaemonConfig& config, const Clock& clock) {
  Result<std::unique_ptr<sim::SimWorld>> world = sim::SimWorld::create(config, clock);
  if (!world) return world.status();
  spdlog::info("simulation: scene {}, {}, expert VLM at {}", config.simulation.scene,
               (*world)->episodes_source(), config.planner.url);
  for (const sim::Episode& episode : (*world)->episodes()) {
    spdlog::info("simulation: episode {}: \"{}\"", episode.id, episode.instruction);
  }
  return std::unique_ptr<SimulationMode>(std::make_unique<WorldSimulation>(std::move(world).value()));
}

}  // namespace robostral
