#include "sim/mode/sim_episode_part.hpp"

#include <spdlog/spdlog.h>

#include "sim/mode/sim_fault_command.hpp"
#include "sim/report/episode_report.hpp"
#include "sim/world/navigation_metrics.hpp"

namespace robostral::sim {
namespace {

constexpr Duration kTrajectoryStep = millis(100);

}  // namespace

SimEpisodePart::SimEpisodePart(SimWorld& world, Runtime& runtime, dds::Participant* participant)
    : world_(world), runtime_(runtime) {
  if (participant == nullptr || !world.config().fault_topic) return;
  Result<dds::Reader<dds::msg::String>> reader = dds::Reader<dds::msg::String>::create(
      *participant, "/robostral/sim/fault", dds::QosProfile::kRosDefault);
  if (reader) {
    faults_ = std::move(reader).value();
  } else {
    spdlog::error("simulation: no fault topic: {}", reader.status().message());
  }
}

std::vector<dds_entity_t> SimEpisodePart::readers() const {
  if (!faults_.valid()) return {};
  return {faults_.handle()};
}

Status SimEpisodePart::instruct(const std::string& text) {
  const Episode* episode = world_.find_episode(text);
  if (episode == nullptr) {
    return Status(StatusCode::kNotFound, "simulation: no episode of the " + world_.episodes_source() +
                                             " has this instruction (robostral-sim episodes --list FILE "
                                             "prints an episode file's)");
  }
  if (runtime_.state() == LifecycleState::kEstop || runtime_.state() == LifecycleState::kFault) {
    return Status(StatusCode::kFault, "instruction refused: the robot is in " +
                                          std::string(to_string(runtime_.state())) +
                                          " (release or reset first)");
  }
  if (running_) runtime_.cancel();  // its report is written when the runtime has stopped it
  ++request_.teleport_seq;
  request_.teleport_to = episode->start;
  world_.platform().request(request_);
  pending_ = episode;
  teleported_at_ = 0;
  spdlog::info("simulation: episode {} — moving the robot to its start ({:.2f}, {:.2f})", episode->id,
               episode->start.x, episode->start.y);
  return Status::ok();
}

void SimEpisodePart::step(Timestamp now) {
  take_faults();
  SimWorldState state;
  world_.platform().state_tap().read(state);
  if (running_) follow(now, state);
  if (pending_ != nullptr && !running_) begin_when_ready(now, state);
}

void SimEpisodePart::begin_when_ready(Timestamp now, const SimWorldState& state) {
  if (state.teleport_seq != request_.teleport_seq) return;
  if (teleported_at_ == 0) teleported_at_ = state.stamp;
  // The planner's first image must show the start, or the expert would label an image of the
  // previous place.
  const FramePtr frame = runtime_.frames().latest();
  if (!frame || frame->capture_time <= teleported_at_) return;
  const Episode& episode = *pending_;
  pending_ = nullptr;
  world_.expert().set_episode(episode.goal, world_.camera_model());
  if (Status s = runtime_.instruct(episode.instruction); !s) {
    spdlog::error("simulation: episode {}: {}", episode.id, s.message());
    return;
  }
  Running run;
  run.episode = &episode;
  run.started = now;
  run.finished_before = runtime_.snapshot().episodes_finished;
  run.planner_before = runtime_.planner().counters();
  run.planner_seen = run.planner_before;
  run.contacts_before = state.contacts;
  run.trace = EpisodeTrace(kTrajectoryStep, now);
  run.result.episode = episode;
  running_ = std::move(run);
}

void SimEpisodePart::follow(Timestamp now, const SimWorldState& state) {
  Running& run = *running_;
  run.trace.sample(now, state.pose, run.result);
  const planner::PlannerCounters counters = runtime_.planner().counters();
  note_failed_calls(run.planner_seen, counters, state.pose.translation(), run.result.vlm.failed);
  run.planner_seen = counters;
  run.trace.note_waypoint(
      runtime_.snapshot().waypoint, [this](Timestamp t) { return world_.pose_at_capture(t); }, run.result);
  const LifecycleState lifecycle = runtime_.state();
  if (lifecycle == LifecycleState::kNavigating) {
    if (now - run.started > seconds(world_.config().time_limit_s)) {
      runtime_.cancel();
      finish(now, state, "timeout");
    }
    return;
  }
  const bool stopped = runtime_.snapshot().episodes_finished > run.finished_before;
  finish(now, state, lifecycle == LifecycleState::kIdle && stopped ? "stop" : runtime_.state_reason());
}

void SimEpisodePart::finish(Timestamp now, const SimWorldState& state, const std::string& reason) {
  Running run = std::move(*running_);
  running_.reset();
  EpisodeResult& result = run.result;
  result.trajectory.push_back(state.pose.translation());
  result.stop_reason = reason;
  result.vlm.counts = counts_since(run.planner_before, runtime_.planner().counters());
  result.vlm.unanswered = unanswered_calls(result.vlm.counts);
  result.vlm_calls = result.vlm.counts.calls;
  result.collisions = state.contacts - run.contacts_before;
  result.time_s = to_seconds(now - run.started);
  Result<EpisodeMetrics> metrics = episode_metrics(world_.path_finder(), result.trajectory, run.episode->goal,
                                                   run.episode->shortest_m, reason == "stop");
  if (!metrics) {
    spdlog::error("simulation: episode {}: metrics: {}", run.episode->id, metrics.status().message());
    return;
  }
  result.metrics = *metrics;
  spdlog::info(
      "simulation: episode {} ended ({}): navigation error {:.2f} m, success {}, SPL {:.2f}, {} VLM calls, "
      "{} collisions, {:.1f} s",
      run.episode->id, reason, result.metrics.navigation_error_m, result.metrics.success ? "yes" : "no",
      result.metrics.spl, result.vlm_calls, result.collisions, result.time_s);
  const std::string& out_dir = world_.config().out_dir;
  if (!out_dir.empty()) {
    Status written = report_started_ ? Status::ok() : start_report(out_dir);
    report_started_ = true;
    if (written)
      written = write_episode_report(out_dir, "daemon", result, world_.scene(), world_.path_finder());
    if (!written) spdlog::error("simulation: episode report: {}", written.message());
  }
  results_.push_back(std::move(result));
}

void SimEpisodePart::stop(Timestamp /*now*/) {
  const std::string& out_dir = world_.config().out_dir;
  if (out_dir.empty() || results_.empty()) return;
  if (Status s = write_summary(out_dir, {ModeResults{"daemon", results_}}, nullptr); !s) {
    spdlog::error("simulation: summary: {}", s.message());
  }
}

void SimEpisodePart::take_faults() {
  if (!faults_.valid()) return;
  faults_.take([this](const dds::msg::String& sample, const dds_sample_info_t&) {
    const std::string command = sample.data != nullptr ? sample.data : "";
    if (Status s = inject(command); !s) {
      spdlog::warn("simulation: fault '{}' refused: {}", command, s.message());
    } else {
      // With the daemon's monotonic time: the fault tests measure from it in the recording's clock.
      spdlog::warn("simulation: fault injected: {} (monotonic {} ns)", command, monotonic_now());
    }
  });
}

Status SimEpisodePart::inject(const std::string& command) {
  return apply_fault_command(command, world_, request_);
}

}  // namespace robostral::sim
