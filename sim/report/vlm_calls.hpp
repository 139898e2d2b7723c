// What became of an episode's VLM calls, counted as the daemon's planner counts them
// (planner/planner_counters.hpp: answers that became a waypoint, rejections by reason, time-outs,
// HTTP errors, no connection, oversized replies, cancelled calls), and where the robot was when a
// call was rejected or failed, which the episode's map marks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "planner/planner_counters.hpp"

namespace robostral::sim {

struct FailedCall {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the robot, scene frame
  // "rejected:<reason>" (planner/answer.hpp's names: "rejected:unparsable"), "timeout",
  // "http_error", "unavailable" or "oversized".
  std::string outcome;
  bool rejected() const { return outcome.rfind("rejected:", 0) == 0; }
};

struct VlmCalls {
  planner::PlannerCounters counts;
  // Calls started but not answered when the episode ended (the one in flight at its end).
  std::uint64_t unanswered = 0;
  std::vector<FailedCall> failed;  // in the order they happened
};

// Appends a FailedCall at `where` for every rejection and failure counted in `now` but not in
// `before` (the counters of one planner, read twice).
void note_failed_calls(const planner::PlannerCounters& before, const planner::PlannerCounters& now,
                       const Eigen::Vector2d& where, std::vector<FailedCall>& out);

// What one planner's counters grew by from `before` to `now` (an episode of a longer-running daemon).
planner::PlannerCounters counts_since(const planner::PlannerCounters& before,
                                      const planner::PlannerCounters& now);

// Adds every counter of `counts` onto `total` (a run's totals over its episodes).
void add_counts(const planner::PlannerCounters& counts, planner::PlannerCounters& total);

// calls − every outcome counted: the calls still in flight when the counters were read.
std::uint64_t unanswered_calls(const planner::PlannerCounters& counts);

// {"calls":N,"waypoints":N,"rejected":{"bad_response":0,...every reason},"timeouts":N,
//  "http_errors":N,"unavailable":N,"oversized":N,"cancelled":N,"unanswered":N}
nlohmann::json vlm_calls_json(const VlmCalls& calls);

}  // namespace robostral::sim
