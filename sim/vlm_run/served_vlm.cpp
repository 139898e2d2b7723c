// A served VLM's command-line options (sim/vlm_run/served_vlm.hpp).
#include "sim/vlm_run/served_vlm.hpp"

#include <array>
#include <cstdlib>
#include <utility>

namespace robostral::sim {
namespace {

constexpr std::array<std::pair<const char*, OutputFormat>, 6> kFormats{
    {{"native", OutputFormat::kNative},
     {"molmo", OutputFormat::kMolmo},
     {"molmo2", OutputFormat::kMolmo2},
     {"qwen2_5_vl", OutputFormat::kQwen25Vl},
     {"qwen2_vl", OutputFormat::kQwen2Vl},
     {"qwen3_vl", OutputFormat::kQwen3Vl}}};

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

Result<OutputFormat> parse_output_format(const std::string& text) {
  for (const auto& [name, format] : kFormats) {
    if (text == name) return format;
  }
  return Status(StatusCode::kInvalidArgument,
                "--format: '" + text + "' is not native, molmo, molmo2, qwen2_5_vl, qwen2_vl or qwen3_vl");
}

std::string_view output_format_name(OutputFormat format) {
  for (const auto& [name, value] : kFormats) {
    if (value == format) return name;
  }
  return "native";
}

Result<std::string> chat_completions_url(const std::string& url) {
  if (url.rfind("http://", 0) != 0 && url.rfind("https://", 0) != 0)
    return Status(StatusCode::kInvalidArgument,
                  "--vlm: '" + url + "' is not an http:// or https:// URL (e.g. http://127.0.0.1:8000/v1)");
  std::string out = url;
  while (ends_with(out, "/")) out.pop_back();
  if (ends_with(out, "/chat/completions")) return out;
  if (ends_with(out, "/v1")) return out + "/chat/completions";
  return out + "/v1/chat/completions";
}

std::string served_vlm_error(const ServedVlm& vlm) {
  if (vlm.url.empty()) {
    if (!vlm.model.empty() || !vlm.format.empty() || !vlm.api_key_env.empty())
      return "--vlm-model, --format and --api-key-env name a served VLM: give its --vlm URL too";
    return {};
  }
  if (Result<std::string> url = chat_completions_url(vlm.url); !url) return url.status().message();
  if (!vlm.format.empty()) {
    if (Result<OutputFormat> format = parse_output_format(vlm.format); !format)
      return format.status().message();
  }
  if (!vlm.api_key_env.empty()) {
    const char* key = std::getenv(vlm.api_key_env.c_str());
    if (key == nullptr || *key == '\0')
      return "--api-key-env: the environment variable " + vlm.api_key_env + " is not set";
  }
  return {};
}

void apply_served_vlm(const ServedVlm& vlm, PlannerConfig& planner) {
  if (vlm.url.empty()) return;
  if (Result<std::string> url = chat_completions_url(vlm.url)) planner.url = *url;
  if (!vlm.model.empty()) planner.model = vlm.model;
  if (!vlm.format.empty()) {
    if (Result<OutputFormat> format = parse_output_format(vlm.format)) planner.output_format = *format;
  }
  if (!vlm.api_key_env.empty()) {
    planner.api_key_env = vlm.api_key_env;
    planner.api_key_file.clear();
  }
}

}  // namespace robostral::sim
