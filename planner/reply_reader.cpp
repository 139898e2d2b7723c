#include "planner/reply_reader.hpp"

#include <nlohmann/json.hpp>

namespace robostral::planner {

ReplyReading read_reply(const std::string& reply, const OutputParser& parser,
                        const AnswerValidator& validator, const ImageContext& image, cv::Size native_size) {
  const nlohmann::json json = nlohmann::json::parse(reply, nullptr, false);
  const nlohmann::json* content = nullptr;
  const nlohmann::json* finish = nullptr;
  if (json.is_object() && json.contains("choices") && json["choices"].is_array() &&
      !json["choices"].empty()) {
    const nlohmann::json& choice = json["choices"][0];
    if (choice.is_object() && choice.contains("message") && choice["message"].is_object()) {
      const auto it = choice["message"].find("content");
      if (it != choice["message"].end() && it->is_string()) content = &*it;
    }
    if (choice.is_object() && choice.contains("finish_reason")) finish = &choice["finish_reason"];
  }
  if (content == nullptr) {
    return {Rejection{RejectReason::kBadResponse,
                      "the reply is not a chat completion with choices[0].message.content"},
            reply};
  }
  std::string text = content->get<std::string>();
  if (finish != nullptr && finish->is_string() && finish->get<std::string>() == "length") {
    return {Rejection{RejectReason::kTruncated, "the model ran out of tokens (raise planner.max_tokens)"},
            std::move(text)};
  }
  const ParseResult parsed = parser.parse(text, image);
  if (const auto* rejection = std::get_if<Rejection>(&parsed)) return {*rejection, std::move(text)};
  return {validator.validate(std::get<Answer>(parsed), native_size), std::move(text)};
}

}  // namespace robostral::planner
