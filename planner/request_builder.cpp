#include "planner/request_builder.hpp"

#include <nlohmann/json.hpp>

namespace robostral::planner {
namespace {

std::string json_string(std::string_view text) {
  // Invalid UTF-8 (an instruction from a bad client) is replaced rather than thrown on.
  return nlohmann::json(std::string(text)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string render(const std::string& templ, std::string_view instruction) {
  static constexpr std::string_view kPlaceholder = "{instruction}";
  std::string out = templ;
  const auto at = out.find(kPlaceholder);
  if (at == std::string::npos) return out + " " + std::string(instruction);
  out.replace(at, kPlaceholder.size(), instruction);
  return out;
}

}  // namespace

std::string RequestBuilder::native_schema() {
  const nlohmann::json number = {{"type", "number"}};
  nlohmann::json point = {{"type", "object"},
                          {"properties",
                           {{"action", {{"const", "point"}}},
                            {"u", number},
                            {"v", number},
                            {"dtheta", number},
                            {"dx", number},
                            {"dy", number}}},
                          {"required", {"action", "u", "v", "dtheta", "dx", "dy"}},
                          {"additionalProperties", false}};
  nlohmann::json move = {
      {"type", "object"},
      {"properties", {{"action", {{"const", "move"}}}, {"dx", number}, {"dy", number}, {"dtheta", number}}},
      {"required", {"action", "dx", "dy", "dtheta"}},
      {"additionalProperties", false}};
  nlohmann::json stop = {{"type", "object"},
                         {"properties", {{"action", {{"const", "stop"}}}}},
                         {"required", nlohmann::json::array({"action"})},
                         {"additionalProperties", false}};
  return nlohmann::json{{"anyOf", {point, move, stop}}}.dump();
}

RequestBuilder::RequestBuilder(const PlannerConfig& config) : config_(config) {
  tail_ = R"(,{"type":"text","text":)" + json_string(config_.query_prompt) + "}]}]";
  if (config_.structured_output && config_.output_format == OutputFormat::kNative) {
    tail_ +=
        R"(,"response_format":{"type":"json_schema","json_schema":{"name":"waypoint","strict":true,"schema":)" +
        native_schema() + "}}";
  }
  tail_ += '}';
  set_instruction("");
}

void RequestBuilder::set_instruction(std::string_view instruction) {
  head_ = "{\"model\":" + json_string(config_.model) +
          ",\"max_tokens\":" + std::to_string(config_.max_tokens) +
          ",\"temperature\":" + nlohmann::json(config_.temperature).dump() +
          R"(,"stream":false,"messages":[)" + R"({"role":"system","content":)" +
          json_string(config_.system_prompt) + "}," + R"({"role":"user","content":[{"type":"text","text":)" +
          json_string(render(config_.instruction_template, instruction)) + "}";
}

void RequestBuilder::build(const FrameHistory& history, std::string& out) const {
  std::size_t total = head_.size() + tail_.size();
  for (std::size_t i = 0; i < history.size(); ++i) total += history.at(i).content_part.size() + 1;
  out.clear();
  out.reserve(total);
  out += head_;
  for (std::size_t i = 0; i < history.size(); ++i) {
    out += ',';
    out += history.at(i).content_part;
  }
  out += tail_;
}

void RequestBuilder::build_compact(const FrameHistory& history, std::string& out) const {
  out.clear();
  out += head_;
  for (std::size_t i = 0; i < history.size(); ++i) {
    out += R"(,{"type":"image_url","image_url":{"url":)";
    out += json_string("frame:" + history.at(i).id);
    out += "}}";
  }
  out += tail_;
}

}  // namespace robostral::planner
