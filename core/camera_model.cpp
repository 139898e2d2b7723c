// Pixel ↔ ray ↔ ground projections (core/camera_model.hpp).
#include "core/camera_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <string>

namespace robostral {
namespace {

// Rays this close to the horizon (their downward component, unit ray) are treated as above it:
// their floor point would be numerically meaningless.
constexpr double kMinDownward = 1e-9;

std::string pixel_text(double u, double v) {
  return "pixel (" + std::to_string(u) + ", " + std::to_string(v) + ")";
}

}  // namespace

std::string_view to_string(ProjectionFailure failure) {
  switch (failure) {
    case ProjectionFailure::kNone: return "none";
    case ProjectionFailure::kNotFinite: return "not finite";
    case ProjectionFailure::kOutsideImage: return "outside the image";
    case ProjectionFailure::kAboveHorizon: return "above the horizon";
    case ProjectionFailure::kBeyondRange: return "beyond the floor range";
    case ProjectionFailure::kBehindCamera: return "behind the camera";
  }
  return "unknown";
}

Eigen::Matrix3d base_from_camera_body(const CameraMount& m) {
  return (Eigen::AngleAxisd(m.yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(m.pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(m.roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d camera_body_from_optical() {
  // Optical axes expressed in the body frame: x right = -y, y down = -z, z forward = x.
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0.0, 0.0, 1.0,  //
      -1.0, 0.0, 0.0,                  //
      0.0, -1.0, 0.0;
  return body_from_optical;
}

Result<CameraModel> CameraModel::create(const CameraGeometry& geometry) {
  const CameraIntrinsics& in = geometry.intrinsics;
  if (in.width <= 0 || in.height <= 0) {
    return Status(StatusCode::kInvalidArgument, "camera.intrinsics: width and height must be positive, got " +
                                                    std::to_string(in.width) + "x" +
                                                    std::to_string(in.height));
  }
  if (!(in.fx > 0.0) || !(in.fy > 0.0) || !std::isfinite(in.fx) || !std::isfinite(in.fy)) {
    return Status(StatusCode::kInvalidArgument,
                  "camera.intrinsics: fx and fy must be positive focal lengths in pixels");
  }
  const std::size_t k = in.distortion.size();
  if (k != 0 && k != 4 && k != 5 && k != 8) {
    return Status(
        StatusCode::kInvalidArgument,
        "camera.intrinsics.distortion: expected 0, 4, 5 or 8 coefficients (OpenCV order k1 k2 p1 p2 "
        "[k3 [k4 k5 k6]]), got " +
            std::to_string(k));
  }
  if (!(geometry.mount.height_m > 0.0)) {
    return Status(StatusCode::kInvalidArgument,
                  "camera.mount.height_m: the camera must be above the floor (got " +
                      std::to_string(geometry.mount.height_m) + " m)");
  }
  if (!(geometry.max_ground_range_m > 0.0)) {
    return Status(StatusCode::kInvalidArgument, "camera.max_ground_range_m must be positive");
  }

  CameraModel model;
  model.geometry_ = geometry;
  const CameraMount& m = geometry.mount;
  model.base_from_optical_ = base_from_camera_body(m) * camera_body_from_optical();
  model.centre_ = {m.x_m, m.y_m, m.height_m};
  model.camera_matrix_ = (cv::Mat_<double>(3, 3) << in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0);
  if (k > 0) {
    model.distortion_ = cv::Mat(1, static_cast<int>(k), CV_64F);
    for (std::size_t i = 0; i < k; ++i)
      model.distortion_.at<double>(0, static_cast<int>(i)) = in.distortion[i];
  }
  return model;
}

bool CameraModel::contains(double u, double v) const {
  // Pixel centres sit at integers; the image covers [-0.5, size - 0.5).
  const auto& in = geometry_.intrinsics;
  return u >= -0.5 && v >= -0.5 && u < static_cast<double>(in.width) - 0.5 &&
         v < static_cast<double>(in.height) - 0.5;
}

Eigen::Vector3d CameraModel::ray_in_base(double u, double v) const {
  double xn = 0.0;
  double yn = 0.0;
  const auto& in = geometry_.intrinsics;
  if (distortion_.empty()) {
    xn = (u - in.cx) / in.fx;
    yn = (v - in.cy) / in.fy;
  } else {
    // The default 5 iterations leave millipixel errors on strong lenses; iterate to convergence.
    const cv::Mat src = (cv::Mat_<double>(1, 2) << u, v);
    cv::Mat dst;
    cv::undistortPoints(src.reshape(2), dst, camera_matrix_, distortion_, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
    const cv::Vec2d p = dst.at<cv::Vec2d>(0, 0);
    xn = p[0];
    yn = p[1];
  }
  return (base_from_optical_ * Eigen::Vector3d(xn, yn, 1.0)).normalized();
}

GroundHit CameraModel::pixel_to_ground(double u, double v) const {
  GroundHit hit;
  if (!std::isfinite(u) || !std::isfinite(v)) {
    hit.failure = ProjectionFailure::kNotFinite;
    return hit;
  }
  if (!contains(u, v)) {
    hit.failure = ProjectionFailure::kOutsideImage;
    return hit;
  }
  const Eigen::Vector3d ray = ray_in_base(u, v);
  if (ray.z() > -kMinDownward) {
    hit.failure = ProjectionFailure::kAboveHorizon;
    return hit;
  }
  const double range = -centre_.z() / ray.z();
  hit.range_m = range;
  if (range > geometry_.max_ground_range_m) {
    hit.failure = ProjectionFailure::kBeyondRange;
    return hit;
  }
  const Eigen::Vector3d p = centre_ + range * ray;
  hit.point = {p.x(), p.y()};
  return hit;
}

Result<Eigen::Vector2d> CameraModel::ground_point(double u, double v) const {
  const GroundHit hit = pixel_to_ground(u, v);
  if (hit.ok()) return hit.point;
  std::string what = pixel_text(u, v) + " has no floor point: " + std::string(to_string(hit.failure));
  if (hit.failure == ProjectionFailure::kOutsideImage) {
    what += " (image is " + std::to_string(geometry_.intrinsics.width) + "x" +
            std::to_string(geometry_.intrinsics.height) + "; pixels are in the native resolution)";
  } else if (hit.failure == ProjectionFailure::kBeyondRange) {
    what += " (" + std::to_string(hit.range_m) + " m > camera.max_ground_range_m " +
            std::to_string(geometry_.max_ground_range_m) + ")";
  } else if (hit.failure == ProjectionFailure::kAboveHorizon) {
    what += " (check camera.mount.pitch_rad: positive looks down)";
  }
  return Status(StatusCode::kOutOfRange, what);
}

PixelHit CameraModel::point_to_pixel(const Eigen::Vector3d& point_base) const {
  PixelHit hit;
  if (!point_base.allFinite()) {
    hit.failure = ProjectionFailure::kNotFinite;
    return hit;
  }
  const Eigen::Vector3d p = base_from_optical_.transpose() * (point_base - centre_);
  if (p.z() <= 1e-9) {
    hit.failure = ProjectionFailure::kBehindCamera;
    return hit;
  }
  const auto& in = geometry_.intrinsics;
  if (distortion_.empty()) {
    hit.pixel = {in.fx * p.x() / p.z() + in.cx, in.fy * p.y() / p.z() + in.cy};
  } else {
    const cv::Mat object = (cv::Mat_<double>(1, 3) << p.x(), p.y(), p.z());
    const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
    cv::Mat image;
    cv::projectPoints(object.reshape(3), zero, zero, camera_matrix_, distortion_, image);
    const cv::Vec2d q = image.at<cv::Vec2d>(0, 0);
    hit.pixel = {q[0], q[1]};
  }
  hit.in_image = contains(hit.pixel.x(), hit.pixel.y());
  return hit;
}

}  // namespace robostral
