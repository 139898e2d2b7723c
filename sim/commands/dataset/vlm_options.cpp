#include "sim/commands/dataset/vlm_options.hpp"

#include <sstream>

#include "sim/commands/dataset/dataset_options.hpp"
#include "sim/world/scene_name.hpp"

namespace robostral::sim::dataset {
namespace {

Status invalid(const std::string& message) {
  return Status(StatusCode::kInvalidArgument, message);
}

}  // namespace

Result<LabelPath> parse_label_path(const std::string& text) {
  if (text == "reference") return LabelPath::kReference;
  if (text == "replan") return LabelPath::kReplan;
  return invalid("--label-path: '" + text + "' is not reference or replan");
}

Status check_options(const VlmDatasetOptions& o) {
  if (o.out.empty()) return invalid("--out DIR is required");
  if (o.episodes == 0) return invalid("--episodes N must be at least 1");
  if (Result<OutputFormat> f = parse_output_format(o.format); !f) return f.status();
  if (Result<LabelPath> p = parse_label_path(o.label_path); !p) return p.status();
  if (o.camera_width < 16 || o.camera_height < 16 || o.camera_width > 4096 || o.camera_height > 4096)
    return invalid("--camera-width/--camera-height: 16 to 4096");
  if ((o.image_width == 0) != (o.image_height == 0) || o.image_width < 0 || o.image_height < 0 ||
      o.image_width > 4096 || o.image_height > 4096)
    return invalid("--image-width/--image-height: both 0 (native) or both 1 to 4096");
  if (o.jpeg_quality < 1 || o.jpeg_quality > 100) return invalid("--jpeg-quality: 1 to 100");
  if (o.max_frames < 1 || o.trim_frames < 1 || o.trim_frames > o.max_frames)
    return invalid("--max-frames/--trim-frames: 1 <= trim <= max");
  if (!(o.step_s > 0.0) || o.step_s > 60.0) return invalid("--step-s: above 0, at most 60");
  if (o.max_steps < 1 || o.max_steps > 1000) return invalid("--max-steps: 1 to 1000");
  if (Result<ShardSpec> shard = parse_shard(o.shard); !shard) return shard.status();
  if (Result<std::vector<std::string>> scenes = parse_scene_list(o.scenes); !scenes)
    return invalid("--scenes: " + scenes.status().message());
  return {};
}

PlannerConfig planner_config(const VlmDatasetOptions& o) {
  PlannerConfig config;
  config.output_format = *parse_output_format(o.format);
  config.image_width = o.image_width;
  config.image_height = o.image_height;
  config.jpeg_quality = o.jpeg_quality;
  config.max_frames = o.max_frames;
  config.trim_frames = o.trim_frames;
  return config;
}

std::string command_line(const VlmDatasetOptions& o) {
  std::ostringstream s;
  s << "robostral-sim dataset vlm --out " << o.out << " --episodes " << o.episodes << " --scenes " << o.scenes
    << " --seed " << o.seed << " --shard " << o.shard << " --format " << o.format << " --label-path "
    << o.label_path << " --camera-width " << o.camera_width << " --camera-height " << o.camera_height
    << " --image-width " << o.image_width << " --image-height " << o.image_height << " --jpeg-quality "
    << o.jpeg_quality << " --max-frames " << o.max_frames << " --trim-frames " << o.trim_frames
    << " --step-s " << o.step_s << " --max-steps " << o.max_steps << (o.tar ? " --tar" : "");
  return s.str();
}

}  // namespace robostral::sim::dataset
