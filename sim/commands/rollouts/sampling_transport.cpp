// The rollouts' sampling transport (sim/commands/rollouts/sampling_transport.hpp).
#include "sim/commands/rollouts/sampling_transport.hpp"

#include "sim/commands/dataset/dataset_seed.hpp"

namespace robostral::sim::rollouts {

std::string with_sampling_fields(const std::string& body, std::uint64_t seed) {
  const std::size_t close = body.find_last_of('}');
  if (close == std::string::npos) return body;
  return body.substr(0, close) + R"(,"logprobs":true,"seed":)" + std::to_string(seed) + body.substr(close);
}

std::uint64_t call_seed(std::uint64_t run_seed, std::uint64_t episode, int rollout, int call) {
  return dataset::mix_seed(
             {run_seed, episode, static_cast<std::uint64_t>(rollout), static_cast<std::uint64_t>(call)}) >>
         33;
}

void SamplingTransport::start_rollout(std::uint64_t run_seed, std::uint64_t episode, int rollout) {
  const std::lock_guard<std::mutex> lock(mutex_);
  run_seed_ = run_seed;
  episode_ = episode;
  rollout_ = rollout;
  calls_ = 0;
}

Result<std::string> SamplingTransport::complete(const std::string& body, const std::atomic<bool>& cancel) {
  std::uint64_t seed = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    last_request_ = body;
    seed = call_seed(run_seed_, episode_, rollout_, calls_++);
    last_seed_ = seed;
  }
  return inner_.complete(with_sampling_fields(body, seed), cancel);
}

std::string SamplingTransport::last_request() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_request_;
}

std::uint64_t SamplingTransport::last_seed() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_seed_;
}

}  // namespace robostral::sim::rollouts
