// Camera: one source of images (a V4L2 device, a GStreamer pipeline, a video file, a folder of
// images, or a test double). It only delivers pixels; CameraLoop stamps, numbers, checks and
// stores them, and owns the fault and re-open policy.
#pragma once

#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

#include "core/status.hpp"
#include "core/time.hpp"

namespace robostral {

class Camera {
 public:
  virtual ~Camera() = default;

  // Opens (or re-opens) the source. The error says which device or path failed and why.
  virtual Status open() = 0;
  virtual void close() = 0;

  // The next image, BGR 8-bit, in a freshly allocated buffer (it is shared with readers afterwards
  // and must never be written again). Live sources wait at most one frame period; file and folder
  // sources return at once. kUnavailable with end_of_stream() true: a file or folder has ended.
  virtual Result<cv::Mat> read() = 0;

  // When the image the last successful read() returned was captured, for sources that know it
  // better than the time read() returns (a ROS 2 topic: header stamp or arrival time). nullopt:
  // CameraLoop stamps the image with its clock when read() returns.
  virtual std::optional<Timestamp> last_capture_time() const { return std::nullopt; }

  // A file or folder has delivered its last image (and does not loop).
  virtual bool end_of_stream() const { return false; }
  // Files and folders deliver as fast as they are asked, so CameraLoop paces them at the configured
  // rate; live sources deliver at their own rate.
  virtual bool paced() const = 0;
  // "V4L2 /dev/video0", "folder /data/run1": for messages.
  virtual std::string describe() const = 0;
};

}  // namespace robostral
