// read_reply: a chat-completion reply to the Waypoint it means, or the Rejection saying why not —
// the steps the planner applies to every answer (choices[0].message.content, finish_reason, the
// output parser, the validator). Shared with `robostral-nav replay`, which re-reads recorded replies
// with the same code.
#pragma once

#include <opencv2/core/types.hpp>
#include <string>

#include "planner/answer_validator.hpp"
#include "planner/output_parser.hpp"

namespace robostral::planner {

struct ReplyReading {
  ValidationResult result;  // the Waypoint's mode and geometry (seq and context left to the caller)
  std::string text;         // the model's text, or the whole reply when it has none
};

ReplyReading read_reply(const std::string& reply, const OutputParser& parser,
                        const AnswerValidator& validator, const ImageContext& image, cv::Size native_size);

}  // namespace robostral::planner
