// The full mode's timed transport to a served VLM (sim/episode_run/measured_transport.hpp).
#include "sim/episode_run/measured_transport.hpp"

#include <chrono>

namespace robostral::sim {

Result<std::string> MeasuredTransport::complete(const std::string& body, const std::atomic<bool>& cancel) {
  const Timestamp start = monotonic_now();
  Result<std::string> reply = inner_->complete(body, cancel);
  const Duration took = monotonic_now() - start;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++completed_;
    last_ = took;
  }
  finished_.notify_all();
  return reply;
}

Duration MeasuredTransport::wait_for_call() {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool answered = finished_.wait_for(lock, std::chrono::nanoseconds(wait_limit_),
                                           [this] { return completed_ > waited_; });
  if (!answered) {
    waited_ = completed_ + 1;  // that call is given up on: its answer, when it comes, is not the next's
    return wait_limit_;
  }
  waited_ = completed_;
  return last_;
}

}  // namespace robostral::sim
