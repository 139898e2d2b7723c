// An episode's VLM call outcomes (sim/report/vlm_calls.hpp).
#include "sim/report/vlm_calls.hpp"

#include <nlohmann/json.hpp>

namespace robostral::sim {
namespace {

void repeat(std::uint64_t times, const Eigen::Vector2d& where, const std::string& outcome,
            std::vector<FailedCall>& out) {
  for (std::uint64_t i = 0; i < times; ++i) out.push_back({where, outcome});
}

std::uint64_t grown(std::uint64_t before, std::uint64_t now) {
  return now > before ? now - before : 0;
}

}  // namespace

void note_failed_calls(const planner::PlannerCounters& before, const planner::PlannerCounters& now,
                       const Eigen::Vector2d& where, std::vector<FailedCall>& out) {
  for (std::size_t i = 0; i < planner::kRejectReasonCount; ++i) {
    const auto reason = static_cast<planner::RejectReason>(i);
    repeat(grown(before.rejects[i], now.rejects[i]), where, "rejected:" + std::string(to_string(reason)),
           out);
  }
  repeat(grown(before.timeouts, now.timeouts), where, "timeout", out);
  repeat(grown(before.http_errors, now.http_errors), where, "http_error", out);
  repeat(grown(before.unavailable, now.unavailable), where, "unavailable", out);
  repeat(grown(before.oversized, now.oversized), where, "oversized", out);
}

planner::PlannerCounters counts_since(const planner::PlannerCounters& before,
                                      const planner::PlannerCounters& now) {
  planner::PlannerCounters d;
  d.calls = grown(before.calls, now.calls);
  d.successes = grown(before.successes, now.successes);
  d.timeouts = grown(before.timeouts, now.timeouts);
  d.http_errors = grown(before.http_errors, now.http_errors);
  d.unavailable = grown(before.unavailable, now.unavailable);
  d.oversized = grown(before.oversized, now.oversized);
  d.cancelled = grown(before.cancelled, now.cancelled);
  for (std::size_t i = 0; i < planner::kRejectReasonCount; ++i)
    d.rejects[i] = grown(before.rejects[i], now.rejects[i]);
  return d;
}

void add_counts(const planner::PlannerCounters& c, planner::PlannerCounters& total) {
  total.calls += c.calls;
  total.successes += c.successes;
  total.timeouts += c.timeouts;
  total.http_errors += c.http_errors;
  total.unavailable += c.unavailable;
  total.oversized += c.oversized;
  total.cancelled += c.cancelled;
  for (std::size_t i = 0; i < planner::kRejectReasonCount; ++i) total.rejects[i] += c.rejects[i];
}

std::uint64_t unanswered_calls(const planner::PlannerCounters& c) {
  const std::uint64_t outcomes = c.successes + c.total_rejects() + c.timeouts + c.http_errors +
                                 c.unavailable + c.oversized + c.cancelled;
  return c.calls > outcomes ? c.calls - outcomes : 0;
}

nlohmann::json vlm_calls_json(const VlmCalls& calls) {
  const planner::PlannerCounters& c = calls.counts;
  nlohmann::json rejected = nlohmann::json::object();
  for (std::size_t i = 0; i < planner::kRejectReasonCount; ++i)
    rejected[std::string(to_string(static_cast<planner::RejectReason>(i)))] = c.rejects[i];
  return {{"calls", c.calls},         {"waypoints", c.successes},     {"rejected", rejected},
          {"timeouts", c.timeouts},   {"http_errors", c.http_errors}, {"unavailable", c.unavailable},
          {"oversized", c.oversized}, {"cancelled", c.cancelled},     {"unanswered", calls.unanswered}};
}

}  // namespace robostral::sim
