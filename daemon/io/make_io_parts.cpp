#include "daemon/io/make_io_parts.hpp"

#include "daemon/api/daemon_api.hpp"
#include "daemon/recording/recording_part.hpp"
#include "daemon/sim/sim_episode_part.hpp"

namespace robostral {

Result<IoParts> make_io_parts(const DaemonConfig& config, Runtime& runtime, dds::Participant* participant,
                              sim::SimWorld* world) {
  IoParts io;
  // Instructions go to the simulator first when there is one: it moves the robot to the episode's start.
  io.instruct = [&runtime](const std::string& text) { return runtime.instruct(text); };
  if (world != nullptr) {
    auto episodes = std::make_unique<sim::SimEpisodePart>(*world, runtime, participant);
    io.instruct = [part = episodes.get()](const std::string& text) { return part->instruct(text); };
    io.parts.push_back(std::move(episodes));
  }
  // The DDS API, after the simulator so that its instructions reach the simulator's sink.
  if (participant != nullptr && config.dds.enabled && config.api.enabled) {
    Result<std::unique_ptr<DaemonApi>> api =
        DaemonApi::create(config.api, runtime, *participant, io.instruct, config.platform.name);
    if (!api) return api.status();
    io.parts.push_back(std::move(api).value());
  }
  if (config.recording.enabled) {
    io.parts.push_back(std::make_unique<recording::RecordingPart>(runtime, config.recording,
                                                                  recording::default_recording_name()));
  }
  return io;
}

}  // namespace robostral
