// The rollouts' records (sim/commands/rollouts/rollout_record.hpp).
#include "sim/commands/rollouts/rollout_record.hpp"

#include <cstdio>

#include "planner/answer.hpp"

namespace robostral::sim::rollouts {
namespace {

// choices[0] of a chat completion, or null.
const nlohmann::json* first_choice(const nlohmann::json& reply) {
  if (!reply.is_object()) return nullptr;
  const auto choices = reply.find("choices");
  if (choices == reply.end() || !choices->is_array() || choices->empty() || !choices->front().is_object())
    return nullptr;
  return &choices->front();
}

nlohmann::ordered_json answer_text(const nlohmann::json* choice) {
  if (choice == nullptr) return nullptr;
  const auto message = choice->find("message");
  if (message == choice->end() || !message->is_object()) return nullptr;
  const auto content = message->find("content");
  if (content == message->end() || !content->is_string()) return nullptr;
  return content->get<std::string>();
}

nlohmann::ordered_json finish_reason(const nlohmann::json* choice) {
  if (choice == nullptr) return nullptr;
  const auto finish = choice->find("finish_reason");
  if (finish == choice->end() || !finish->is_string()) return nullptr;
  return finish->get<std::string>();
}

}  // namespace

std::optional<std::vector<TokenLogprob>> reply_logprobs(const std::string& reply) {
  const nlohmann::json json = nlohmann::json::parse(reply, nullptr, false);
  const nlohmann::json* choice = first_choice(json);
  if (choice == nullptr) return std::nullopt;
  const auto logprobs = choice->find("logprobs");
  if (logprobs == choice->end() || !logprobs->is_object()) return std::nullopt;
  const auto content = logprobs->find("content");
  if (content == logprobs->end() || !content->is_array()) return std::nullopt;
  std::vector<TokenLogprob> out;
  for (const nlohmann::json& entry : *content) {
    if (!entry.is_object() || !entry.contains("token") || !entry["token"].is_string() ||
        !entry.contains("logprob") || !entry["logprob"].is_number())
      return std::nullopt;
    out.push_back({entry["token"].get<std::string>(), entry["logprob"].get<double>()});
  }
  return out;
}

std::string rollout_frame_path(std::uint64_t episode, int rollout, int call) {
  char path[64];
  std::snprintf(path, sizeof path, "frames/%08llu/%03d/%04d.jpg", static_cast<unsigned long long>(episode),
                rollout, call);
  return path;
}

Result<nlohmann::ordered_json> request_with_frame_files(const std::string& body,
                                                        const std::vector<std::string>& images) {
  nlohmann::ordered_json request = nlohmann::ordered_json::parse(body, nullptr, false);
  if (request.is_discarded() || !request.contains("messages"))
    return Status(StatusCode::kInvalidArgument, "the planner's request is not a chat completions body");
  std::size_t k = 0;
  for (nlohmann::ordered_json& message : request["messages"]) {
    if (!message.contains("content") || !message["content"].is_array()) continue;
    for (nlohmann::ordered_json& part : message["content"]) {
      if (!part.is_object() || part.value("type", "") != "image_url") continue;
      if (k < images.size()) part["image_url"]["url"] = images[k];
      ++k;
    }
  }
  if (k != images.size())
    return Status(StatusCode::kInvalidArgument, "the request holds " + std::to_string(k) +
                                                    " images, not the " + std::to_string(images.size()) +
                                                    " of the history");
  return request;
}

nlohmann::ordered_json call_json(const CallRecord& r) {
  const planner::VlmExchange& x = *r.exchange;
  const nlohmann::json reply = nlohmann::json::parse(x.reply, nullptr, false);
  const nlohmann::json* choice = first_choice(reply);
  nlohmann::ordered_json line;
  line["episode"] = r.episode;
  line["rollout"] = r.rollout;
  line["call"] = r.call;
  line["seed"] = r.seed;
  line["pose"] = {r.pose.x, r.pose.y, r.pose.theta};
  line["images"] = r.images;
  line["request"] = r.request;
  line["answer"] = answer_text(choice);
  line["finish_reason"] = finish_reason(choice);
  if (const std::optional<std::vector<TokenLogprob>> tokens = reply_logprobs(x.reply)) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const TokenLogprob& t : *tokens) list.push_back({{"token", t.token}, {"logprob", t.logprob}});
    line["logprobs"] = std::move(list);
  } else {
    line["logprobs"] = nullptr;
  }
  line["outcome"] = std::string(planner::to_string(x.outcome));
  line["reason"] = x.reason;
  line["error"] = x.error;
  return line;
}

nlohmann::ordered_json rollout_json(const EpisodeResult& result, int rollout, const RolloutSettings& s,
                                    double reward, double advantage) {
  const EpisodeMetrics& m = result.metrics;
  nlohmann::ordered_json line;
  line["episode"] = result.episode.id;
  line["scene"] = result.episode.scene;
  line["instruction"] = result.episode.instruction;
  line["rollout"] = rollout;
  line["group"] = s.group;
  line["seed"] = s.seed;
  line["temperature"] = s.temperature;
  line["model"] = s.model;
  line["format"] = s.format;
  line["calls"] = result.vlm_calls;
  line["stop_reason"] = result.stop_reason;
  line["distance_to_goal_m"] = m.navigation_error_m;
  line["reward"] = reward;
  line["advantage"] = advantage;
  line["success"] = m.success;
  line["oracle_success"] = m.oracle_success;
  line["spl"] = m.spl;
  line["path_length_m"] = m.path_length_m;
  line["shortest_m"] = m.shortest_m;
  const Eigen::Vector2d end = result.trajectory.back();
  line["final_position"] = {end.x(), end.y()};
  const nlohmann::json outcomes = vlm_calls_json(result.vlm);
  line["vlm_outcomes"] = nlohmann::ordered_json::parse(outcomes.dump());
  return line;
}

}  // namespace robostral::sim::rollouts
