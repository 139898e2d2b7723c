// Ros2ImageCamera: a ROS 2 image topic (sensor_msgs/CompressedImage JPEG/PNG, or sensor_msgs/Image
// rgb8/bgr8) as a Camera, through drivers/dds without ROS. The io thread takes the samples (its
// IoTask, registered on the dds::IoLoop) and only copies the newest one's bytes into a
// lock-protected latest-image slot; the camera thread's read() waits at most one frame period for
// a new one, decodes it (ros2_image_decode.hpp) and returns it. So DDS is never called from the
// camera thread and a slow JPEG decode never delays the io thread's other work.
//
// Capture time: the header stamp converted to our monotonic clock with the wall-minus-monotonic
// offset measured at arrival, when the stamp is plausible (camera.max_stamp_age_s); otherwise the
// arrival time (the io thread's `now` when it took the sample). Capture times strictly increase.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "drivers/camera/camera.hpp"
#include "drivers/camera/camera_config.hpp"
#include "drivers/camera/ros2_image_decode.hpp"
#include "drivers/dds/dds_endpoint.hpp"
#include "drivers/dds/dds_io_loop.hpp"

namespace robostral {

struct Ros2CameraCounters {
  std::uint64_t received = 0;          // valid samples taken from the topic
  std::uint64_t delivered = 0;         // images read() returned
  std::uint64_t overwritten = 0;       // replaced by a newer sample before read() took them
  std::uint64_t bad_size = 0;          // rejected: Image step / data length do not match its size
  std::uint64_t unknown_encoding = 0;  // rejected: Image not rgb8/bgr8, CompressedImage not JPEG/PNG
  std::uint64_t undecodable = 0;       // rejected: JPEG/PNG that does not decode
  std::uint64_t arrival_stamped = 0;   // header stamp implausible: stamped with the arrival time
};

class Ros2ImageCamera final : public Camera, private dds::IoTask {
 public:
  // Subscribes config.topic (config.message must be compressed or raw, as the config loader
  // resolves it) on `participant` and registers the take on `loop`. Errors name the topic.
  static Result<std::unique_ptr<Ros2ImageCamera>> create(const CameraConfig& config,
                                                         dds::Participant& participant, dds::IoLoop& loop);
  ~Ros2ImageCamera() override;  // unregisters from the loop (waits for a running io step)
  Ros2ImageCamera(const Ros2ImageCamera&) = delete;
  Ros2ImageCamera& operator=(const Ros2ImageCamera&) = delete;

  // Forgets an image that arrived before (it would be stale); the subscription itself stays.
  Status open() override;
  void close() override;
  // The newest image that arrived since the last read, or kUnavailable ("no new image") after one
  // frame period (camera.fps), or kInvalidArgument with the counted reason for a malformed one.
  Result<cv::Mat> read() override;
  std::optional<Timestamp> last_capture_time() const override { return last_capture_; }
  bool paced() const override { return false; }
  std::string describe() const override;

  Ros2CameraCounters counters() const;  // any thread
  std::uint32_t matched_publishers() const;

 private:
  Ros2ImageCamera(const CameraConfig& config, dds::IoLoop& loop);
  Timestamp step(Timestamp now) override;  // io thread
  template <typename Sample>
  void store(const Sample& sample, Timestamp now);  // io thread: bytes into incoming_, then the slot

  CameraConfig config_;
  Ros2ImageMessage message_;
  dds::IoLoop& loop_;
  dds::Reader<dds::msg::CompressedImage> compressed_reader_;
  dds::Reader<dds::msg::Image> raw_reader_;
  Duration wait_;
  Duration max_stamp_age_;

  Ros2ImageBytes incoming_;   // io thread only: filled, then swapped into slot_ (buffers are reused)
  Timestamp last_stamp_ = 0;  // io thread only: the previous capture time, to keep them increasing

  mutable std::mutex mutex_;  // guards slot_, fresh_, counters_ between the io and camera threads
  std::condition_variable arrived_;
  Ros2ImageBytes slot_;
  bool fresh_ = false;  // slot_ holds an image read() has not returned yet
  Ros2CameraCounters counters_;

  Ros2ImageBytes work_;  // camera thread only: the image being decoded
  std::optional<Timestamp> last_capture_;
};

}  // namespace robostral
