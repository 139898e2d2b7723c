// The intrinsics a ROS 2 camera driver publishes beside its images (sensor_msgs/CameraInfo, REP-104):
// the topic's name and the conversion into CameraIntrinsics, with the reason when a CameraInfo
// cannot be used as it stands.
#pragma once

#include <string>
#include <string_view>

#include "core/camera_model.hpp"
#include "core/status.hpp"
#include "drivers/dds/dds_messages.hpp"

namespace robostral {

// The CameraInfo topic of an image topic, as image_transport and camera_info_manager name it: a
// trailing "/compressed" (the transport) dropped, then the last segment replaced by "camera_info"
// ("/camera/image_raw/compressed" -> "/camera/camera_info").
std::string camera_info_topic(std::string_view image_topic);

// Which of a CameraInfo's matrices describes the image: K and D the raw image; P, with no
// distortion, a rectified one (image_proc's image_rect, image_rect_color).
enum class CameraInfoImage { kRaw, kRectified };

// kRectified when the image topic's last segment (without "/compressed") starts with "image_rect".
CameraInfoImage camera_info_image(std::string_view image_topic);

// The intrinsics `info` gives a camera configured as `configured` (its size, its mount), checked as
// the configuration loader checks camera.intrinsics (CameraModel::create). kInvalidArgument with the
// reason when the size differs, when binning or a region of interest crop the image, when K (P for
// a rectified image) is not a calibrated pinhole matrix, or when the distortion model is neither
// plumb_bob (5 coefficients) nor rational_polynomial (8): the camera model has no other.
Result<CameraIntrinsics> intrinsics_from_camera_info(const dds::msg::CameraInfo& info,
                                                     const CameraGeometry& configured,
                                                     CameraInfoImage image = CameraInfoImage::kRaw);

}  // namespace robostral
