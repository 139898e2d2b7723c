// ROS 2 image messages → BGR pixels: the bytes of a sensor_msgs/Image (rgb8, bgr8) or a
// sensor_msgs/CompressedImage (JPEG, PNG), as copied off the topic, checked and decoded into a
// fresh 8-bit BGR image; and the capture time of an image from its header stamp. Pure functions,
// no DDS: Ros2ImageCamera calls them, tests and fuzzers can too.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.hpp"
#include "core/time.hpp"

namespace robostral {

enum class Ros2ImageMessage : std::uint8_t {
  kCompressed,  // sensor_msgs/CompressedImage: JPEG or PNG bytes
  kRaw,         // sensor_msgs/Image: rgb8 or bgr8 rows
};

// One image as it came off the topic, before decoding.
struct Ros2ImageBytes {
  Ros2ImageMessage message = Ros2ImageMessage::kCompressed;
  std::string encoding;  // Image.encoding, or CompressedImage.format ("jpeg", "rgb8; jpeg compressed bgr8")
  std::uint32_t width = 0;  // Image only
  std::uint32_t height = 0;
  std::uint32_t step = 0;  // bytes per row, Image only
  std::vector<std::uint8_t> data;
  Timestamp capture_time = 0;  // on our monotonic clock (ros2_capture_time)
};

// Why an image was refused; each one is counted separately.
enum class Ros2ImageRejection : std::uint8_t {
  kNone,
  kBadSize,          // Image: step shorter than a row, or data not step × height bytes
  kUnknownEncoding,  // Image: not rgb8/bgr8; CompressedImage: neither JPEG nor PNG
  kUndecodable,      // CompressedImage: JPEG/PNG that OpenCV cannot decode
};

std::string_view to_string(Ros2ImageRejection rejection);

// Decodes into a freshly allocated BGR image (it is shared with readers afterwards). On failure the
// status says what was wrong with the message and `why` says which counter it belongs to.
Result<cv::Mat> decode_ros2_image(const Ros2ImageBytes& image, Ros2ImageRejection& why);

// ROS header stamps are wall-clock (CLOCK_REALTIME) time, ours is monotonic. At arrival (`arrival`,
// our clock) the header's age is `wall_now - header`; when that age is plausible (between slightly
// negative and max_age: the publisher's clock is synchronised with ours) the capture time is
// arrival - age. Otherwise (a zero stamp, simulated time, an unsynchronised machine) it is nullopt
// and the caller stamps the arrival time.
std::optional<Timestamp> ros2_capture_time(Timestamp arrival, std::int64_t header_wall_ns,
                                           std::int64_t wall_now_ns, Duration max_age);

}  // namespace robostral
