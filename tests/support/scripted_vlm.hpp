// A scripted VLM for tests of robostral-sim eval --vlm and rollouts: what a test's script reads from
// the planner's request (how many images, the sampling seed rollouts sends) and writes back (a point
// in each answer format's own convention, a chat completion with token log-probabilities as vLLM
// returns them). Served by tests/support/fake_openai_server.hpp; written for the tests, not the
// simulator's expert.
#pragma once

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/core/types.hpp>
#include <string>
#include <utility>
#include <vector>

#include "planner/planner_config.hpp"
#include "planner/qwen_smart_resize.hpp"

namespace robostral::planner::testing {

// Image content parts in a request body.
inline int image_count(const std::string& body) {
  int n = 0;
  for (std::size_t at = body.find(R"("type":"image_url")"); at != std::string::npos;
       at = body.find(R"("type":"image_url")", at + 1))
    ++n;
  return n;
}

// The body's "seed" (rollouts sends one per call), or -1.
inline std::int64_t request_seed(const std::string& body) {
  const nlohmann::json json = nlohmann::json::parse(body, nullptr, false);
  if (!json.is_object() || !json.contains("seed")) return -1;
  return json["seed"].get<std::int64_t>();
}

// The answer pointing at (u, v), normalised 0-1 of the image sent (`sent` pixels, the current one
// of `images`), in `format`'s convention; Qwen2.5-VL's pixels are of the processor's resize of
// `sent` (with the planner's default factor and pixel bounds), rounded to whole pixels.
inline std::string point_answer(OutputFormat format, double u, double v, int images, cv::Size sent) {
  char text[256];
  switch (format) {
    case OutputFormat::kNative:
      std::snprintf(text, sizeof text, R"({"action":"point","u":%.6f,"v":%.6f,"dtheta":0,"dx":1,"dy":0})", u,
                    v);
      break;
    case OutputFormat::kMolmo:
      std::snprintf(text, sizeof text, R"(<point x="%.3f" y="%.3f" alt="route">route</point>)", 100.0 * u,
                    100.0 * v);
      break;
    case OutputFormat::kMolmo2:
      std::snprintf(text, sizeof text, R"(<points coords="%d 1 %03.0f %03.0f">route</points>)", images,
                    1000.0 * u, 1000.0 * v);
      break;
    case OutputFormat::kQwen25Vl: {
      const PlannerConfig defaults;
      const cv::Size resized =
          *qwen_smart_resize(sent, defaults.qwen_factor, defaults.qwen_min_pixels, defaults.qwen_max_pixels);
      std::snprintf(text, sizeof text, R"([{"point_2d":[%.0f,%.0f],"label":"route"}])", u * resized.width,
                    v * resized.height);
      break;
    }
    default: std::snprintf(text, sizeof text, R"([{"point_2d":[%.0f,%.0f]}])", 1000.0 * u, 1000.0 * v); break;
  }
  return text;
}

// A chat completion whose choice carries `content` and, as vLLM returns them for "logprobs":true,
// choices[0].logprobs.content: one {"token","logprob","bytes","top_logprobs"} per token.
inline std::string completion_with_logprobs(const std::string& content,
                                            const std::vector<std::pair<std::string, double>>& tokens) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& [token, logprob] : tokens) {
    nlohmann::json bytes = nlohmann::json::array();
    for (const char c : token) bytes.push_back(static_cast<int>(static_cast<unsigned char>(c)));
    entries.push_back({{"token", token},
                       {"logprob", logprob},
                       {"bytes", bytes},
                       {"top_logprobs", nlohmann::json::array()}});
  }
  return nlohmann::json{{"id", "chatcmpl-scripted"},
                        {"object", "chat.completion"},
                        {"choices",
                         {{{"index", 0},
                           {"message", {{"role", "assistant"}, {"content", content}}},
                           {"logprobs", {{"content", entries}}},
                           {"finish_reason", "stop"}}}}}
      .dump();
}

}  // namespace robostral::planner::testing
