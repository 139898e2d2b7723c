// The teleport protocol (sim/expert/teleport_episode.hpp) with a served VLM in the expert's place:
// at each call the scene is rendered from the agent's pose with the episode's camera, the daemon's
// planner sends it (sim/vlm_run/planner_driver.hpp: the planner's history, request and client) and
// reads the answer with its parser and validator; an accepted point or displacement moves the agent
// along the path finder's route to its target (sim/expert/teleport_step.hpp), STOP ends the
// episode, and a rejected, timed-out or failed call leaves the agent where it is, counted as in
// the daemon, until STOP or the call limit. Time plays no part: each call waits for its answer.
#pragma once

#include <functional>
#include <string>

#include "core/camera_model.hpp"
#include "core/se2.hpp"
#include "core/status.hpp"
#include "daemon/config/daemon_config.hpp"
#include "planner/chat_transport.hpp"
#include "planner/frame_history.hpp"
#include "planner/planner_config.hpp"
#include "planner/vlm_exchange.hpp"
#include "sim/report/episode_result.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/scene.hpp"

namespace robostral::sim {

struct VlmTeleportOptions {
  PlannerConfig planner;  // the server, model, output format, prompts, image and history settings
  CameraGeometry camera;  // the episode's camera (vlm_episode_camera)
  int max_calls = 60;     // calls, answered or not, before the episode is cut off (counts as no stop)
};

// One call as the teleport run saw it, for callers that keep more than the episode's result
// (robostral-sim rollouts): the call's index from 0, the agent's pose when its frame was rendered,
// the planner's record of it and the history its request was built from (the current frame last).
struct VlmTeleportCall {
  int index = 0;
  Pose2 pose;
  const planner::VlmExchange* exchange = nullptr;
  const planner::FrameHistory* history = nullptr;
};
using VlmCallObserver = std::function<Status(const VlmTeleportCall&)>;

// The camera the full mode renders for an episode: the configuration's lens on the episode's mount.
CameraGeometry vlm_episode_camera(const Episode& episode, const DaemonConfig& config);

// The episode's result: trajectory (start, routes driven, the end), each accepted answer's target
// as a waypoint, stop reason "stop" or "call limit", the calls' outcomes and where the rejected and
// failed ones were, the metrics. Fails when the episode cannot be set up or a call not made at all.
Result<EpisodeResult> run_vlm_teleport_episode(const Scene& scene, const Episode& episode,
                                               const VlmTeleportOptions& options,
                                               planner::ChatTransport& transport,
                                               const VlmCallObserver& on_call = {});

}  // namespace robostral::sim
