// VlmExchange: one planner call as the recorder keeps it — which frame, when it was sent and
// answered, the request (its images replaced by their frame ids, so recordings stay small), the
// server's reply or the error, and what became of it. VlmExchangeQueue hands them from the planner
// thread to the io thread: bounded, mutex-protected and held only for a move, so the planner never
// waits on the io thread; when full the oldest exchange is dropped and counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"
#include "core/waypoint.hpp"

namespace robostral::planner {

enum class ExchangeOutcome : std::uint8_t {
  kWaypoint,   // the answer became a Waypoint
  kRejected,   // parsed or validated and refused (reason says why)
  kTimeout,    // no answer within planner.timeout_s
  kError,      // HTTP error or no connection (error says which)
  kCancelled,  // the instruction changed or the episode ended before the answer came
};

inline std::string_view to_string(ExchangeOutcome outcome) {
  switch (outcome) {
    case ExchangeOutcome::kWaypoint: return "waypoint";
    case ExchangeOutcome::kRejected: return "rejected";
    case ExchangeOutcome::kTimeout: return "timeout";
    case ExchangeOutcome::kError: return "error";
    case ExchangeOutcome::kCancelled: return "cancelled";
  }
  return "error";
}

struct VlmExchange {
  std::uint64_t frame_id = 0;  // the current (context) frame of the call
  Timestamp capture_time = 0;
  Timestamp sent_time = 0;
  Timestamp answered_time = 0;
  int native_width = 0;  // the context frame's pixels, what the validator maps to
  int native_height = 0;
  int sent_width = 0;  // the current image as sent, what the parser's conventions refer to
  int sent_height = 0;
  int image_count = 0;
  std::string
      request;  // the request body with each image as {"type":"image_url","image_url":{"url":"frame:<id>"}}
  std::string reply;  // the server's body (empty on error)
  std::string error;  // the transport's error
  ExchangeOutcome outcome = ExchangeOutcome::kError;
  std::string reason;                // the reject reason ("out_of_bounds"), empty otherwise
  std::optional<Waypoint> waypoint;  // with outcome kWaypoint
};

class VlmExchangeQueue {
 public:
  explicit VlmExchangeQueue(std::size_t capacity = 32) : capacity_(capacity > 0 ? capacity : 1) {}

  void push(VlmExchange exchange) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.size() >= capacity_) {
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(std::move(exchange));
  }
  // Appends every queued exchange to out, oldest first.
  void take(std::vector<VlmExchange>& out) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (VlmExchange& exchange : queue_) out.push_back(std::move(exchange));
    queue_.clear();
  }
  std::uint64_t dropped() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<VlmExchange> queue_;
  std::uint64_t dropped_ = 0;
};

}  // namespace robostral::planner
