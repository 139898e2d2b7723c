// RequestBuilder: the OpenAI chat-completions body for one planner call. Layout, fixed so that
// each call's body extends the previous one byte for byte up to its newest image (docs/vlm.md):
//   {"model":..,"max_tokens":..,"temperature":..,"stream":false,"messages":[
//     {"role":"system","content":SYSTEM},
//     {"role":"user","content":[{"type":"text","text":INSTRUCTION}, IMAGE_1, ..., IMAGE_N(current),
//                               {"type":"text","text":QUERY}]}]
//   [,"response_format":{"type":"json_schema",...}]}
// Nothing that changes from call to call (a time, a counter) comes before the images.
#pragma once

#include <string>
#include <string_view>

#include "planner/frame_history.hpp"
#include "planner/planner_config.hpp"

namespace robostral::planner {

class RequestBuilder {
 public:
  explicit RequestBuilder(const PlannerConfig& config);

  // A new instruction: renders the part of the body before the images once.
  void set_instruction(std::string_view instruction);
  // Writes the body for the history's frames into out (reusing its capacity).
  void build(const FrameHistory& history, std::string& out) const;
  // The same body with each image replaced by {"type":"image_url","image_url":{"url":"frame:<id>"}}
  // (the frame's stable id): what a recording keeps of a request.
  void build_compact(const FrameHistory& history, std::string& out) const;

  // The JSON schema of the native answer format (also what structured output constrains to).
  static std::string native_schema();

 private:
  PlannerConfig config_;
  std::string head_;  // up to and including the instruction's text part
  std::string tail_;  // from the query's text part to the end
};

}  // namespace robostral::planner
