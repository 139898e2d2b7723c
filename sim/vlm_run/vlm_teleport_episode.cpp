// Teleport-mode episodes with a served VLM (sim/vlm_run/vlm_teleport_episode.hpp).
#include "sim/vlm_run/vlm_teleport_episode.hpp"

#include "sim/config/episode_robot_config.hpp"
#include "sim/expert/teleport_step.hpp"
#include "sim/render/scene_renderer.hpp"
#include "sim/vlm_run/planner_driver.hpp"
#include "sim/world/navigation_metrics.hpp"
#include "sim/world/occupancy_grid.hpp"
#include "sim/world/path_finder.hpp"

namespace robostral::sim {
namespace {

// An accepted answer in the form the teleport step takes (the expert's label's fields).
ExpertLabel as_label(const Waypoint& waypoint) {
  ExpertLabel label;
  label.mode = waypoint.mode;
  label.u_px = waypoint.u_px;
  label.v_px = waypoint.v_px;
  label.dx_m = waypoint.dx_m;
  label.dy_m = waypoint.dy_m;
  label.dtheta_rad = waypoint.dtheta_rad;
  return label;
}

}  // namespace

CameraGeometry vlm_episode_camera(const Episode& episode, const DaemonConfig& config) {
  return episode_config(episode, config).camera.geometry;
}

Result<EpisodeResult> run_vlm_teleport_episode(const Scene& scene, const Episode& episode,
                                               const VlmTeleportOptions& options,
                                               planner::ChatTransport& transport,
                                               const VlmCallObserver& on_call) {
  Result<CameraModel> camera = CameraModel::create(options.camera);
  if (!camera) return camera.status();
  const PathFinder finder(OccupancyGrid::build(scene, episode.robot.radius_m));
  const SceneRenderer renderer(scene);
  PlannerDriver driver(options.planner, transport);
  driver.start_episode(episode.instruction);

  EpisodeResult result;
  result.episode = episode;
  Pose2 pose = episode.start;
  result.trajectory.push_back(pose.translation());
  bool stopped = false;
  for (int i = 0; i < options.max_calls && !stopped; ++i) {
    cv::Mat image;
    renderer.render(*camera, pose, image);
    const planner::PlannerCounters before = driver.counters();
    Result<planner::VlmExchange> exchange = driver.call(std::move(image));
    if (!exchange) return exchange.status();
    note_failed_calls(before, driver.counters(), pose.translation(), result.vlm.failed);
    if (on_call) {
      const VlmTeleportCall call{i, pose, &*exchange, &driver.history()};
      if (Status s = on_call(call); !s) return s;
    }
    if (!exchange->waypoint) continue;  // rejected, timed out or failed: the agent stays
    if (exchange->waypoint->mode == WaypointMode::kStop) {
      stopped = true;
      continue;
    }
    const TeleportStep step = teleport_step(*camera, finder, pose, as_label(*exchange->waypoint));
    result.waypoints.push_back(step.target);
    result.trajectory.insert(result.trajectory.end(), step.route.begin(), step.route.end());
    pose = step.pose;
  }
  result.stop_reason = stopped ? "stop" : "call limit";
  result.vlm.counts = driver.counters();
  result.vlm.unanswered = unanswered_calls(result.vlm.counts);
  result.vlm_calls = result.vlm.counts.calls;
  Result<EpisodeMetrics> metrics =
      episode_metrics(finder, result.trajectory, episode.goal, episode.shortest_m, stopped);
  if (!metrics) return metrics.status();
  result.metrics = *metrics;
  return result;
}

}  // namespace robostral::sim
