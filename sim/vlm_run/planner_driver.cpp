// The daemon's planner, one call at a time (sim/vlm_run/planner_driver.hpp).
#include "sim/vlm_run/planner_driver.hpp"

#include <spdlog/logger.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace robostral::sim {
namespace {

// The planner logs every rejection and failed call; the evaluator counts them per episode instead,
// so its logger has no sink (a garbage server would print one warning per call otherwise).
std::shared_ptr<spdlog::logger> quiet_logger() {
  return std::make_shared<spdlog::logger>("robostral-sim-vlm");
}

}  // namespace

PlannerDriver::PlannerDriver(const PlannerConfig& config, planner::ChatTransport& transport)
    : config_(config),
      frames_(FrameStore::kKeptFrames),
      planner_(config, "cam0", frames_, transport, waypoints_, quiet_logger()) {
  planner_.enable_exchange_log();
}

void PlannerDriver::start_episode(const std::string& instruction) {
  planner_.start_episode(instruction, now_);
}

Result<planner::VlmExchange> PlannerDriver::call(cv::Mat image) {
  // The planner calls no more often than min_period_s: each frame comes that much later.
  now_ += std::max(seconds(config_.min_period_s), millis(1));
  Frame frame;
  frame.id = next_id_++;
  frame.capture_time = now_;
  frame.image = std::move(image);
  if (!frames_.push(std::move(frame)))
    return Status(StatusCode::kInternal, "the frame store refused frame " + std::to_string(next_id_ - 1));
  planner_.step(now_);
  if (!planner_.call_in_flight()) {
    return Status(StatusCode::kInternal,
                  "the planner made no call on frame " + std::to_string(next_id_ - 1) +
                      " (is the episode started, or was the frame refused by its history?)");
  }
  // The transport's own time-out (planner.timeout_s) ends every call; the planner's worker thread
  // makes it, this one waits.
  while (planner_.call_in_flight()) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    planner_.step(now_);
  }
  std::vector<planner::VlmExchange> exchanges;
  planner_.take_exchanges(exchanges);
  if (exchanges.size() != 1)
    return Status(StatusCode::kInternal, "the planner logged " + std::to_string(exchanges.size()) +
                                             " exchanges for one call, not 1");
  return std::move(exchanges.front());
}

}  // namespace robostral::sim
