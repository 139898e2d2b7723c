// MeasuredTransport: the planner's transport to a served VLM in a full-mode episode, timed. It
// forwards each call to the planner's own client (planner/vlm_client.hpp, with its time-outs) and
// keeps the wall time the call took, so the simulated scheduler can answer the call after the
// server's real latency (SimSchedulerConfig::call_latency) rather than a modelled one.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "core/time.hpp"
#include "planner/chat_transport.hpp"

namespace robostral::sim {

class MeasuredTransport final : public planner::ChatTransport {
 public:
  // `wait_limit`: the longest wait_for_call() blocks (the planner's time-out and a margin).
  MeasuredTransport(std::unique_ptr<planner::ChatTransport> inner, Duration wait_limit)
      : inner_(std::move(inner)), wait_limit_(wait_limit) {}

  Result<std::string> complete(const std::string& body, const std::atomic<bool>& cancel) override;

  // Blocks until the call after the last one waited for has returned, and gives its wall time
  // (wait_limit when it has not returned by then).
  Duration wait_for_call();

 private:
  std::unique_ptr<planner::ChatTransport> inner_;
  Duration wait_limit_;
  std::mutex mutex_;
  std::condition_variable finished_;
  std::uint64_t completed_ = 0;  // calls returned
  std::uint64_t waited_ = 0;     // calls wait_for_call() has given
  Duration last_ = 0;
};

}  // namespace robostral::sim
