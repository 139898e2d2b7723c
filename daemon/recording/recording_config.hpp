// The `recording` section: MCAP recordings of a run.
#pragma once

#include <cstdint>
#include <string>

namespace robostral {

struct RecordingConfig {
  bool enabled = false;
  std::string directory = "/var/lib/robostral-navd/recordings";
  double max_file_mb = 512.0;   // a file this large is closed and a new one started
  int max_files = 8;            // the oldest file is deleted beyond this many
  double camera_rate_hz = 2.0;  // camera frames recorded per second (JPEG); 0 = only the VLM's frames
  int jpeg_quality = 80;        // of the recorded frames
};

}  // namespace robostral
