// libFuzzer target: the VLM answer parser in every model family's format, on arbitrary text. An
// answer it accepts must carry finite coordinates: anything else must be a rejection with a reason.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "planner/output_parser.hpp"

using namespace robostral;
using robostral::OutputFormat;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // The first byte picks the format, the image count and size; the rest is the model's text.
  const std::uint8_t knobs = data[0];
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  PlannerConfig config;
  config.output_format = static_cast<OutputFormat>(knobs % 6);
  planner::ImageContext image;
  image.sent_size = cv::Size(64 + 32 * (knobs >> 4), 48 + 24 * (knobs >> 4));
  image.image_count = 1 + ((knobs >> 3) & 1) * 7;
  const planner::OutputParser parser(config);
  const planner::ParseResult result = parser.parse(text, image);
  if (const auto* answer = std::get_if<planner::Answer>(&result)) {
    for (const double x : {answer->u, answer->v, answer->dx_m, answer->dy_m, answer->dtheta_rad}) {
      if (!std::isfinite(x)) __builtin_trap();
    }
  } else {
    static_cast<void>(planner::to_string(std::get<planner::Rejection>(result).reason));
  }
  return 0;
}
