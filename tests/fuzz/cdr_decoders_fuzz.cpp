// libFuzzer target: the CDR decoders replay reads recordings with, on arbitrary bytes. Each must
// return a value or a "malformed" error, never read out of bounds or reserve what the bytes cannot hold.
#include <cstddef>
#include <cstdint>
#include <span>

#include "daemon/recording/ros2_cdr_decoders.hpp"

using namespace robostral::recording;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  static_cast<void>(decode_string(bytes));
  static_cast<void>(decode_odometry(bytes));
  static_cast<void>(decode_twist_stamped(bytes));
  static_cast<void>(decode_pose_stamped(bytes));
  static_cast<void>(decode_path(bytes));
  static_cast<void>(decode_compressed_image(bytes));
  return 0;
}
