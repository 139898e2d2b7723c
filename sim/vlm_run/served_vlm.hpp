// A served VLM named on the command line (robostral-sim eval --vlm, rollouts --vlm): the endpoint,
// the model name, the answer format and the API key's environment variable, applied over the
// configuration's planner section, and the answer formats' names (shared with dataset vlm --format).
#pragma once

#include <string>
#include <string_view>

#include "core/status.hpp"
#include "planner/planner_config.hpp"

namespace robostral::sim {

struct ServedVlm {
  std::string url;          // empty: none (the simulator's expert answers)
  std::string model;        // empty: planner.model
  std::string format;       // empty: planner.output.format
  std::string api_key_env;  // empty: the configuration's key (planner.api_key_env / api_key_file)
};

// "native", "molmo", "molmo2", "qwen2_5_vl", "qwen2_vl", "qwen3_vl" (planner.output.format's names).
Result<OutputFormat> parse_output_format(const std::string& text);
std::string_view output_format_name(OutputFormat format);

// The chat-completions endpoint of --vlm: a URL ending in /chat/completions as given, one ending
// in /v1 with /chat/completions added, any other (http://host:8000) with /v1/chat/completions.
// Only http:// and https:// URLs.
Result<std::string> chat_completions_url(const std::string& url);

// What is wrong with the options (an unknown format, a URL that is not http(s), an API key
// variable that is not set), or empty.
std::string served_vlm_error(const ServedVlm& vlm);

// `planner` talking to the served VLM: planner.url, and model, output format and api_key_env
// where given (the key then from that variable only). Call served_vlm_error first.
void apply_served_vlm(const ServedVlm& vlm, PlannerConfig& planner);

}  // namespace robostral::sim
