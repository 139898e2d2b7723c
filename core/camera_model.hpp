// The camera's geometry and the projections through it: pixel → ray → ground point in the base
// frame, and back. Shared by the policy (a pointed pixel becomes a floor target), the simulator's
// renderer and the overlays, so all of them agree on where a pixel lies.
//
// Frames: the base frame is REP-103 (x forward, y left, z up) with its origin on the floor under
// the base; the ground is the plane z = 0. The camera's optical frame is OpenCV's (x right, y down,
// z along the optical axis). Pixels are in the camera's native resolution, u right, v down.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string_view>
#include <vector>

#include "core/status.hpp"

namespace robostral {

// Pinhole intrinsics plus OpenCV's distortion model.
struct CameraIntrinsics {
  int width = 640;  // native resolution, pixels
  int height = 480;
  double fx = 500.0;  // focal lengths, pixels
  double fy = 500.0;
  double cx = 319.5;  // principal point, pixels
  double cy = 239.5;
  // OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6]]): empty, 4, 5 or 8 values; empty = none.
  std::vector<double> distortion;
};

// Where the camera sits on the base. The camera looks along the base's +x axis when yaw, pitch
// and roll are zero; the angles are applied yaw (about z), then pitch (about the yawed y), then
// roll (about the optical axis).
struct CameraMount {
  double height_m = 0.4;   // optical centre above the floor
  double pitch_rad = 0.0;  // positive looks down
  double roll_rad = 0.0;   // positive rolls the camera's left side up (clockwise seen from behind)
  double yaw_rad = 0.0;    // positive looks left
  double x_m = 0.0;        // optical centre ahead of the base origin
  double y_m = 0.0;        // optical centre left of the base origin
};

// The `camera.intrinsics` and `camera.mount` configuration (docs/configuration.md).
struct CameraGeometry {
  CameraIntrinsics intrinsics;
  CameraMount mount;
  double max_ground_range_m = 30.0;  // floor points farther than this count as missing the floor
};

// The camera's body frame (at the optical centre; x along the optical axis, y left, z up: ROS's
// camera_link) in the base frame: the mount's yaw, then pitch, then roll.
Eigen::Matrix3d base_from_camera_body(const CameraMount& mount);
// The optical frame (x right, y down, z along the optical axis) in the body frame.
Eigen::Matrix3d camera_body_from_optical();

// Why a pixel has no floor point (or a point no pixel).
enum class ProjectionFailure : std::uint8_t {
  kNone,
  kNotFinite,     // NaN or infinite input
  kOutsideImage,  // the pixel lies outside the native resolution
  kAboveHorizon,  // the ray points at or above the horizon: it never meets the floor
  kBeyondRange,   // the ray meets the floor farther than max_ground_range_m (grazing the horizon)
  kBehindCamera,  // the point lies behind the camera's image plane
};

std::string_view to_string(ProjectionFailure failure);

// A pixel's floor point, or why there is none.
struct GroundHit {
  ProjectionFailure failure = ProjectionFailure::kNone;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // (x, y) on the floor, base frame
  double range_m = 0.0;                             // distance from the optical centre
  bool ok() const { return failure == ProjectionFailure::kNone; }
};

// A 3D point's pixel, or why there is none.
struct PixelHit {
  ProjectionFailure failure = ProjectionFailure::kNone;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // (u, v); may lie outside the image, see in_image
  bool in_image = false;
  bool ok() const { return failure == ProjectionFailure::kNone; }
};

class CameraModel {
 public:
  // Checks the geometry (positive focal lengths and size, camera above the floor, a supported
  // number of distortion coefficients) and precomputes the rotation.
  static Result<CameraModel> create(const CameraGeometry& geometry);

  const CameraGeometry& geometry() const { return geometry_; }
  const CameraIntrinsics& intrinsics() const { return geometry_.intrinsics; }

  // The undistorted viewing ray of a pixel, unit length, in the base frame.
  Eigen::Vector3d ray_in_base(double u, double v) const;
  // The optical centre in the base frame.
  Eigen::Vector3d optical_centre() const { return centre_; }

  // Pixel → ray → floor (z = 0). Rejects pixels outside the image, above the horizon or whose
  // floor point is beyond the configured range.
  GroundHit pixel_to_ground(double u, double v) const;
  // The same, as a Result whose message names the pixel and the reason (for logs and callers).
  Result<Eigen::Vector2d> ground_point(double u, double v) const;

  // A point in the base frame → pixel (with distortion). Rejects points behind the camera.
  PixelHit point_to_pixel(const Eigen::Vector3d& point_base) const;
  // A floor point (x, y, 0) → pixel.
  PixelHit ground_to_pixel(const Eigen::Vector2d& point_base) const {
    return point_to_pixel({point_base.x(), point_base.y(), 0.0});
  }

  bool contains(double u, double v) const;

 private:
  CameraModel() = default;

  CameraGeometry geometry_;
  Eigen::Matrix3d base_from_optical_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  cv::Mat camera_matrix_;  // 3x3 CV_64F
  cv::Mat distortion_;     // 1xK CV_64F, empty for none
};

}  // namespace robostral
