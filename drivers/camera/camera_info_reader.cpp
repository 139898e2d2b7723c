#include "drivers/camera/camera_info_reader.hpp"

#include <chrono>
#include <optional>
#include <sstream>
#include <thread>

#include "drivers/dds/dds_endpoint.hpp"

namespace robostral {
namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(10);

}  // namespace

Result<CameraIntrinsics> read_camera_info_intrinsics(dds::Participant& participant, const std::string& topic,
                                                     const CameraGeometry& configured, CameraInfoImage image,
                                                     Duration timeout) {
  auto reader = dds::Reader<dds::msg::CameraInfo>::create(participant, topic);
  if (!reader) return reader.status();
  const Timestamp give_up = monotonic_now() + timeout;
  std::optional<Result<CameraIntrinsics>> converted;
  for (;;) {
    // The first sample decides: a driver publishes the same calibration with every image.
    reader->take([&](const dds::msg::CameraInfo& info, const dds_sample_info_t&) {
      if (!converted) converted = intrinsics_from_camera_info(info, configured, image);
    });
    if (converted) return std::move(*converted);
    if (monotonic_now() >= give_up) break;
    std::this_thread::sleep_for(kPollPeriod);
  }
  std::ostringstream why;
  why << "no CameraInfo within " << to_seconds(timeout) << " s (" << reader->matched_writers()
      << " publishers matched)";
  return Status(StatusCode::kUnavailable, why.str());
}

}  // namespace robostral
