#include "sim/episode_run/episode_runner.hpp"

#include <algorithm>
#include <numbers>
#include <utility>

#include "daemon/recording/recording_part.hpp"
#include "daemon/runtime/make_runtime_policy.hpp"
#include "daemon/runtime/runtime.hpp"
#include "planner/vlm_client.hpp"
#include "sim/config/episode_robot_config.hpp"
#include "sim/episode_run/measured_transport.hpp"
#include "sim/episode_run/timed_policy.hpp"
#include "sim/expert/expert_labeller.hpp"
#include "sim/expert_server/capture_log.hpp"
#include "sim/render/scene_renderer.hpp"
#include "sim/render/sim_camera.hpp"
#include "sim/report/episode_trace.hpp"
#include "sim/robot/sim_robot.hpp"
#include "sim/world/collision.hpp"
#include "sim/world/occupancy_grid.hpp"
#include "sim/world/path_finder.hpp"
#include "sim/world/scene_loader.hpp"

namespace robostral::sim {
namespace {

// The robot drives straight at a pointed target, so the expert only points where the whole robot
// (with a margin for tracking error) can drive straight; the labeller's default is looser, made for
// the teleport protocol, which follows the path finder's route instead. With contact handling, and
// no point beyond what the planner's validation accepts.
ExpertConfig full_mode_expert(const EpisodeRunOptions& options) {
  ExpertConfig expert;
  expert.reach_radius_fraction = options.reach_radius_fraction;
  expert.max_displacement_m = options.max_displacement_m;
  return closed_loop_expert_config(
      expert, std::min(options.config.planner.max_abs_dx_m, options.config.planner.max_abs_dy_m));
}

// The runtime's parts for one episode: the camera rendering the robot's true pose (each capture
// logged for the expert), the planner's client of the expert server (or, timed when `measured` is
// given, of the served VLM; `measured` then points at it), the configured policy (timed, its
// deadline on `policy_clock`; `timed` points at it), the robot.
Result<RuntimeParts> episode_parts(const DaemonConfig& config, const Scene& scene, const CameraModel& camera,
                                   const Clock& clock, std::unique_ptr<SimRobot> robot, CaptureLog& captures,
                                   ComputeClock& policy_clock, TimedPolicy*& timed,
                                   MeasuredTransport** measured) {
  RuntimeParts parts;
  parts.camera = std::make_unique<SimCamera>(std::make_shared<const SceneRenderer>(scene), camera, clock,
                                             [&sim_robot = *robot, &captures](Timestamp t) {
                                               captures.record(t, sim_robot.true_pose());
                                               return sim_robot.true_pose();
                                             });
  Result<std::unique_ptr<planner::VlmClient>> client = planner::VlmClient::create(config.planner);
  if (!client) return client.status();
  if (measured != nullptr) {
    // The planner's time-out bounds every call; the margin covers the hand-over to its worker.
    auto timed_client = std::make_unique<MeasuredTransport>(std::move(client).value(),
                                                            seconds(config.planner.timeout_s + 5.0));
    *measured = timed_client.get();
    parts.transport = std::move(timed_client);
  } else {
    parts.transport = std::move(client).value();
  }
  Result<std::unique_ptr<FallbackPolicy>> policy =
      make_runtime_fallback_policy(config, robot->capabilities(), policy_clock);
  if (!policy) return policy.status();
  auto timed_policy = std::make_unique<TimedPolicy>(std::move(policy).value(), policy_clock);
  timed = timed_policy.get();
  parts.policy = std::move(timed_policy);
  parts.platform = std::move(robot);
  return parts;
}

// A recorder stepped after each io step, when the run is recorded.
std::unique_ptr<recording::RecordingPart> attach_recorder(Runtime& runtime, SimScheduler& scheduler,
                                                          const EpisodeRunOptions& options) {
  if (!options.recording.enabled) return nullptr;
  auto recorder =
      std::make_unique<recording::RecordingPart>(runtime, options.recording, options.recording_name);
  // Simulated time outruns the writer thread: wait for it, so the recording holds every record.
  scheduler.set_after_io([part = recorder.get()](Timestamp now) {
    part->step(now);
    (void)part->wait_until_written(seconds(10.0));
  });
  return recorder;
}

// From the instruction to STOP, a fault or the time limit; the result's time and stop reason.
Status run_to_end(Runtime& runtime, SimScheduler& scheduler, const Clock& clock, const Episode& episode,
                  double time_limit_s, EpisodeResult& result) {
  const Timestamp start = clock.now();
  if (Status s = runtime.start(start); !s) return s;
  if (Status s = runtime.instruct(episode.instruction); !s) return s;
  scheduler.run_until(start + seconds(time_limit_s), [&runtime] {
    const LifecycleState state = runtime.state();
    return state == LifecycleState::kFault ||
           (state == LifecycleState::kIdle && runtime.snapshot().episodes_finished > 0);
  });
  result.time_s = to_seconds(clock.now() - start);
  const LifecycleState final_state = runtime.state();
  result.stop_reason = final_state == LifecycleState::kIdle    ? "stop"
                       : final_state == LifecycleState::kFault ? runtime.state_reason()
                                                               : "timeout";
  return Status::ok();
}

// The recorder's last step once the runtime has stopped, and what it wrote.
void finish_recording(recording::RecordingPart& recorder, Runtime& runtime, Timestamp now,
                      EpisodeResult& result) {
  runtime.io_step(now);
  recorder.stop(now);
  result.recording_files = recorder.files();
  result.recorded_counts = recorder.written_per_topic();
  result.recording_errors = recorder.counters().write_errors;
}

}  // namespace

Result<EpisodeResult> run_episode_full(const Episode& episode, const EpisodeRunOptions& options) {
  Result<Scene> scene = load_named_scene(episode.scene);
  if (!scene) return scene.status();
  const double radius = episode.robot.radius_m;
  const PathFinder finder(OccupancyGrid::build(*scene, radius));
  const ExpertLabeller labeller(*scene, finder, full_mode_expert(options));
  const CollisionWorld walls(*scene);
  DaemonConfig config = episode_config(episode, options.config);
  // The true camera renders and labels; the runtime is told the one with the field-of-view error.
  const CameraGeometry rendered = config.camera.geometry;
  config.camera.geometry = with_fov_error(rendered, options.fov_error);
  Result<CameraModel> camera = CameraModel::create(rendered);
  if (!camera) return camera.status();

  ManualClock clock(seconds(1.0));
  ComputeClock policy_clock(clock, options.policy_wall_time);
  TimedPolicy* policy = nullptr;
  auto robot_owner = std::make_unique<SimRobot>(config.platform.sim, "sim");
  SimRobot& robot = *robot_owner;
  robot.set_true_pose(episode.start);
  // Walls stop the robot: a step that would enter one ends at the contact point.
  robot.set_motion_constraint([&walls, radius](const Pose2& from, const Pose2& to, bool& blocked) {
    const DiscMotion motion = walls.move_disc(from, to, radius);
    blocked = motion.collided;
    return motion.pose;
  });

  CaptureLog captures;
  std::unique_ptr<ExpertServer> expert;
  if (!options.served_vlm) {
    expert = std::make_unique<ExpertServer>(
        labeller, config.planner, [&captures](Timestamp t) { return captures.at(t); }, options.expert_faults);
    if (Status s = expert->start(); !s) return s;
    expert->set_episode(episode.goal, *camera);
    config.planner.url = expert->url();
  }

  MeasuredTransport* measured = nullptr;
  Result<RuntimeParts> parts = episode_parts(config, *scene, *camera, clock, std::move(robot_owner), captures,
                                             policy_clock, policy, options.served_vlm ? &measured : nullptr);
  if (!parts) return parts.status();
  Runtime runtime(config, std::move(parts).value(), clock);

  EpisodeResult result;
  result.episode = episode;
  result.policy = config.policy.kind;
  result.rendered_hfov_deg = horizontal_fov_rad(camera->intrinsics()) * 180.0 / std::numbers::pi;
  result.runtime_hfov_deg =
      horizontal_fov_rad(runtime.config().camera.geometry.intrinsics) * 180.0 / std::numbers::pi;
  SimSchedulerConfig scheduling = options.scheduler;
  if (measured != nullptr) scheduling.call_latency = [measured] { return measured->wait_for_call(); };
  SimScheduler scheduler(runtime, clock, std::move(scheduling));
  EpisodeTrace trace(seconds(options.trajectory_step_s), clock.now());
  planner::PlannerCounters seen;
  scheduler.set_before_control([&](Timestamp now) {
    trace.sample(now, robot.true_pose(), result);
    const planner::PlannerCounters counters = runtime.planner().counters();
    note_failed_calls(seen, counters, robot.true_pose().translation(), result.vlm.failed);
    seen = counters;
    trace.note_waypoint(
        runtime.snapshot().waypoint, [&captures](Timestamp t) { return captures.at(t); }, result);
  });
  std::unique_ptr<recording::RecordingPart> recorder = attach_recorder(runtime, scheduler, options);

  if (Status s = run_to_end(runtime, scheduler, clock, episode, options.time_limit_s, result); !s) return s;
  result.vlm.counts = runtime.planner().counters();
  result.vlm.unanswered = unanswered_calls(result.vlm.counts);
  result.vlm_calls = result.vlm.counts.calls;
  result.collisions = robot.contacts();
  result.policy_figures = policy->figures();
  (void)runtime.stop(clock.now());
  if (recorder) finish_recording(*recorder, runtime, clock.now(), result);
  result.trajectory.emplace_back(robot.true_pose().x, robot.true_pose().y);

  Result<EpisodeMetrics> metrics = episode_metrics(finder, result.trajectory, episode.goal,
                                                   episode.shortest_m, result.stop_reason == "stop");
  if (!metrics) return metrics.status();
  result.metrics = *metrics;
  return result;
}

}  // namespace robostral::sim
