// SamplingTransport: the planner's transport for a rollout's calls. It adds what sampling for
// reinforcement learning needs to the body the planner built, after its last field so the prefix
// the server caches stays the planner's byte for byte: `"logprobs":true` (the sampled tokens'
// log-probabilities, choices[0].logprobs.content in vLLM's chat completions) and `"seed":N` (the
// call's own sampling seed, so a run is repeatable for its --seed). It keeps the body the planner
// built for the call's record, then forwards to the planner's HTTP client.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include "planner/chat_transport.hpp"

namespace robostral::sim::rollouts {

// `body` (a JSON object) with ,"logprobs":true,"seed":N before its closing brace.
std::string with_sampling_fields(const std::string& body, std::uint64_t seed);

// The sampling seed of call `call` (from 0) of rollout `rollout` of episode `episode` in a run
// with `run_seed`: 31 bits of SplitMix64 over the four (sim/commands/dataset/dataset_seed.hpp), so
// any shard run sends the same seeds as the unsharded run.
std::uint64_t call_seed(std::uint64_t run_seed, std::uint64_t episode, int rollout, int call);

class SamplingTransport final : public planner::ChatTransport {
 public:
  explicit SamplingTransport(planner::ChatTransport& inner) : inner_(inner) {}

  // A new rollout: its calls, from 0, are sent call_seed(run_seed, episode, rollout, call).
  void start_rollout(std::uint64_t run_seed, std::uint64_t episode, int rollout);
  Result<std::string> complete(const std::string& body, const std::atomic<bool>& cancel) override;
  // The last call's body as the planner built it (without the sampling fields), and its seed.
  std::string last_request() const;
  std::uint64_t last_seed() const;

 private:
  planner::ChatTransport& inner_;
  mutable std::mutex mutex_;  // the planner's worker thread calls, the rollout's thread reads
  std::uint64_t run_seed_ = 0;
  std::uint64_t episode_ = 0;
  int rollout_ = 0;
  int calls_ = 0;
  std::uint64_t last_seed_ = 0;
  std::string last_request_;
};

}  // namespace robostral::sim::rollouts
