// The options of `robostral-sim dataset vlm` and the checks on them: the answer format, the path the
// labels follow, the camera and the planner's image and history settings the data is made for, the
// shard K/N and the scene list (shared with dataset policy: dataset_options.hpp, scene_name.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/status.hpp"
#include "planner/planner_config.hpp"
#include "sim/vlm_run/served_vlm.hpp"

namespace robostral::sim::dataset {

enum class LabelPath : std::uint8_t {
  kReference,  // the teleport protocol on the episode's reference path, unperturbed
  kReplan,     // poses perturbed off that path, each labelled on a path re-planned from it
};

struct VlmDatasetOptions {
  std::string out;
  std::size_t episodes = 0;
  std::string scenes = "apartment,office_corridor,connected_rooms";  // every shipped scene
  std::uint64_t seed = 1;
  std::string shard = "0/1";
  std::string format = "native";         // planner.output.format
  std::string label_path = "reference";  // reference | replan
  int camera_width = 640;                // the rendered (native) frame: camera.width × height
  int camera_height = 480;
  int image_width = 0;  // planner.image.width × height: the size sent (0: native)
  int image_height = 0;
  int jpeg_quality = 90;  // planner.image.jpeg_quality
  int max_frames = 16;    // planner.history.max_frames
  int trim_frames = 8;    // planner.history.trim_frames
  double step_s = 2.0;    // capture time between two VLM steps
  int max_steps = 60;     // VLM steps before an episode is cut off (the teleport protocol's limit)
  bool tar = false;       // also shards/vlm-KKKKK.tar: per step <EEEEEEEE-SSSS>.json and .jpg
};

// The formats' names: sim/vlm_run/served_vlm.hpp's parse_output_format, shared with eval and rollouts.
Result<LabelPath> parse_label_path(const std::string& text);
Status check_options(const VlmDatasetOptions& options);
// The planner configuration the data is made for: defaults, with the options' format, image and history.
PlannerConfig planner_config(const VlmDatasetOptions& options);
// The run's canonical command line (defaults included), for dataset.json.
std::string command_line(const VlmDatasetOptions& options);

}  // namespace robostral::sim::dataset
