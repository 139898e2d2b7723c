// The records of `robostral-sim rollouts` (docs/rl.md, "Rollout format"): per VLM call one line of
// calls-KKKKK.jsonl (the request as the planner built it with its images as frame files, the
// sampled answer, its tokens' log-probabilities, the outcome, the rollout's reward and advantage),
// per rollout one line of rollouts-KKKKK.jsonl (final distance, reward, advantage, success flags).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/se2.hpp"
#include "core/status.hpp"
#include "planner/vlm_exchange.hpp"
#include "sim/report/episode_result.hpp"

namespace robostral::sim::rollouts {

struct TokenLogprob {
  std::string token;
  double logprob = 0.0;
};

// choices[0].logprobs.content[] of a chat completion, each entry's token and logprob (what vLLM
// returns for "logprobs":true); nullopt when the reply carries none.
std::optional<std::vector<TokenLogprob>> reply_logprobs(const std::string& reply);

// "frames/EEEEEEEE/GGG/SSSS.jpg", relative to the output folder: episode id, rollout, call.
std::string rollout_frame_path(std::uint64_t episode, int rollout, int call);

// The planner's body as JSON with the k-th image's data URL replaced by images[k] (a frame file's
// path); kInvalidArgument when it is not JSON or holds another number of images.
Result<nlohmann::ordered_json> request_with_frame_files(const std::string& body,
                                                        const std::vector<std::string>& images);

struct CallRecord {
  std::uint64_t episode = 0;
  int rollout = 0;
  int call = 0;
  std::uint64_t seed = 0;  // the call's sampling seed, sent as "seed"
  Pose2 pose;              // the agent when the frame was rendered, scene frame
  std::vector<std::string> images;
  nlohmann::ordered_json request;
  const planner::VlmExchange* exchange = nullptr;
};

// One line of calls-KKKKK.jsonl, without the rollout's reward and advantage (added when its group
// is done).
nlohmann::ordered_json call_json(const CallRecord& record);

struct RolloutSettings {
  std::size_t group = 1;
  double temperature = 1.0;
  std::uint64_t seed = 1;
  std::string model;
  std::string format;
};

// One line of rollouts-KKKKK.jsonl.
nlohmann::ordered_json rollout_json(const EpisodeResult& result, int rollout, const RolloutSettings& settings,
                                    double reward, double advantage);

}  // namespace robostral::sim::rollouts
