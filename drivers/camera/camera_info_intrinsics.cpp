#include "drivers/camera/camera_info_intrinsics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace robostral {
namespace {

constexpr std::string_view kCompressedTransport = "/compressed";

Status refused(const std::string& why) {
  return Status(StatusCode::kInvalidArgument, why);
}

std::string size_text(std::int64_t width, std::int64_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// The image topic without image_transport's "/compressed".
std::string_view base_topic(std::string_view image_topic) {
  if (image_topic.size() > kCompressedTransport.size() && image_topic.ends_with(kCompressedTransport)) {
    image_topic.remove_suffix(kCompressedTransport.size());
  }
  return image_topic;
}

// Binning and a region of interest mean the image is not the calibrated width x height.
bool crops_or_bins(const dds::msg::CameraInfo& info) {
  const auto& roi = info.roi;
  const bool full_roi =
      (roi.width == 0 && roi.height == 0) ||
      (roi.x_offset == 0 && roi.y_offset == 0 && roi.width == info.width && roi.height == info.height);
  return info.binning_x > 1 || info.binning_y > 1 || !full_roi;
}

struct Pinhole {
  double fx, fy, cx, cy;
};

// K (3x3) or P (3x4), row-major: [fx 0 cx (Tx); 0 fy cy (Ty); 0 0 1 (0)], the pinhole matrix the
// camera model has (no skew). A stereo pair's Tx, Ty place the other camera: they do not matter here.
Result<Pinhole> pinhole_of(std::span<const double> m, std::size_t columns, const std::string& name) {
  if (std::all_of(m.begin(), m.end(), [](double v) { return v == 0.0; })) {
    return refused(name + " is all zeros: the driver has no calibration");
  }
  const auto at = [&](std::size_t row, std::size_t column) { return m[row * columns + column]; };
  const bool layout = at(0, 1) == 0.0 && at(1, 0) == 0.0 && at(2, 0) == 0.0 && at(2, 1) == 0.0 &&
                      at(2, 2) == 1.0 && (columns == 3 || at(2, 3) == 0.0);
  if (!layout) {
    return refused(name + (columns == 3 ? " is not [fx 0 cx; 0 fy cy; 0 0 1]"
                                        : " is not [fx 0 cx Tx; 0 fy cy Ty; 0 0 1 0]"));
  }
  const Pinhole pinhole{at(0, 0), at(1, 1), at(0, 2), at(1, 2)};
  if (!std::isfinite(pinhole.cx) || !std::isfinite(pinhole.cy))
    return refused("cx or cy of " + name + " is not finite");
  return pinhole;
}

// The coefficients, in ROS's order, which is OpenCV's for both models the camera model has.
Result<std::vector<double>> distortion_of(const dds::msg::CameraInfo& info) {
  const std::string model = info.distortion_model != nullptr ? info.distortion_model : "";
  const std::uint32_t n = info.d._length;
  if (n == 0) return std::vector<double>{};
  if (info.d._buffer == nullptr) return refused("D has " + std::to_string(n) + " values but no data");
  const std::span<const double> d(info.d._buffer, n);
  const std::size_t expected = model == "plumb_bob" ? 5 : model == "rational_polynomial" ? 8 : 0;
  if (expected == 0) {
    return refused("distortion model '" + model +
                   "' is not supported (plumb_bob with 5 coefficients, rational_polynomial with 8, or an "
                   "empty D)");
  }
  if (d.size() != expected) {
    return refused(model + " has " + std::to_string(expected) + " coefficients, D has " +
                   std::to_string(d.size()));
  }
  if (!std::all_of(d.begin(), d.end(), [](double v) { return std::isfinite(v); })) {
    return refused("D has a value that is not finite");
  }
  return std::vector<double>(d.begin(), d.end());
}

}  // namespace

std::string camera_info_topic(std::string_view image_topic) {
  const std::string_view base = base_topic(image_topic);
  const std::size_t slash = base.rfind('/');
  const std::string_view parent = slash == std::string_view::npos ? "" : base.substr(0, slash + 1);
  return std::string(parent) + "camera_info";
}

CameraInfoImage camera_info_image(std::string_view image_topic) {
  const std::string_view base = base_topic(image_topic);
  const std::size_t slash = base.rfind('/');
  const std::string_view name = slash == std::string_view::npos ? base : base.substr(slash + 1);
  return name.starts_with("image_rect") ? CameraInfoImage::kRectified : CameraInfoImage::kRaw;
}

Result<CameraIntrinsics> intrinsics_from_camera_info(const dds::msg::CameraInfo& info,
                                                     const CameraGeometry& configured,
                                                     CameraInfoImage image) {
  const CameraIntrinsics& size = configured.intrinsics;
  if (std::cmp_not_equal(info.width, size.width) || std::cmp_not_equal(info.height, size.height)) {
    return refused("CameraInfo is " + size_text(info.width, info.height) + ", camera.width x camera.height " +
                   size_text(size.width, size.height));
  }
  if (crops_or_bins(info)) {
    return refused("binning or a region of interest is set (the image is not the calibrated " +
                   size_text(info.width, info.height) + ")");
  }
  const bool rectified = image == CameraInfoImage::kRectified;
  const Result<Pinhole> pinhole =
      rectified ? pinhole_of(info.p, 4, "P (the topic is rectified)") : pinhole_of(info.k, 3, "K");
  if (!pinhole) return pinhole.status();
  // A rectified image has no distortion left.
  Result<std::vector<double>> distortion = rectified ? std::vector<double>{} : distortion_of(info);
  if (!distortion) return distortion.status();

  CameraGeometry geometry = configured;
  CameraIntrinsics& out = geometry.intrinsics;
  out.fx = pinhole->fx;
  out.fy = pinhole->fy;
  out.cx = pinhole->cx;
  out.cy = pinhole->cy;
  out.distortion = std::move(distortion).value();
  if (Result<CameraModel> model = CameraModel::create(geometry); !model) {
    return refused("the camera model refuses them: " + model.status().message());
  }
  return out;
}

}  // namespace robostral
