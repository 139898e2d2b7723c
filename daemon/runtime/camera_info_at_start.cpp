#include "daemon/runtime/camera_info_at_start.hpp"

#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <string>

#include "drivers/camera/camera_info_intrinsics.hpp"
#include "drivers/camera/camera_info_reader.hpp"

namespace robostral {
namespace {

std::string describe(const CameraIntrinsics& in) {
  return fmt::format("fx={:.3f} fy={:.3f} cx={:.3f} cy={:.3f} distortion=[{:.6g}]", in.fx, in.fy, in.cx,
                     in.cy, fmt::join(in.distortion, ", "));
}

}  // namespace

void take_intrinsics_from_camera_info(CameraConfig& camera, dds::Participant& participant) {
  if (camera.source != "ros2") return;
  const std::string topic = camera_info_topic(camera.topic);
  CameraIntrinsics& intrinsics = camera.geometry.intrinsics;
  if (camera.intrinsics_in_file) {
    spdlog::info("camera: intrinsics from camera.intrinsics ({}); {} not read", describe(intrinsics), topic);
    return;
  }
  if (camera.camera_info_timeout_s <= 0.0) {
    spdlog::info("camera: camera_info_timeout_s is 0: {} not read; default intrinsics ({})", topic,
                 describe(intrinsics));
    return;
  }
  const CameraInfoImage image = camera_info_image(camera.topic);
  Result<CameraIntrinsics> from_topic = read_camera_info_intrinsics(
      participant, topic, camera.geometry, image, seconds(camera.camera_info_timeout_s));
  if (!from_topic) {
    spdlog::warn(
        "camera: CameraInfo on {} not used: {}; default intrinsics ({}: a 65° horizontal field of view)",
        topic, from_topic.status().message(), describe(intrinsics));
    return;
  }
  intrinsics = std::move(from_topic).value();
  spdlog::info("camera: intrinsics from {}{}: {}", topic,
               image == CameraInfoImage::kRectified ? " (P: the image topic is rectified)" : "",
               describe(intrinsics));
}

}  // namespace robostral
