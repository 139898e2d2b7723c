#include "daemon/config/sections.hpp"

namespace robostral::config {

void read_recording(ConfigNode& node, RecordingConfig& out) {
  node.read("enabled", out.enabled);
  node.read("directory", out.directory);
  node.read("max_file_mb", out.max_file_mb, 1.0, 1e6);
  node.read("max_files", out.max_files, 1, 100000);
  node.read("camera_rate_hz", out.camera_rate_hz, 0.0, 100.0);
  node.read("jpeg_quality", out.jpeg_quality, 1, 100);
}

}  // namespace robostral::config
