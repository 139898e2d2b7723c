// The robot's transforms (core/frame_transform.hpp).
#include "core/frame_transform.hpp"

#include <utility>

namespace robostral {
namespace {

// The rotation's quaternion with w >= 0, the sign tf tools print (q and -q are the same rotation).
Eigen::Quaterniond quaternion_of(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  return q;
}

}  // namespace

FrameTransform planar_transform(std::string parent, std::string child, const Pose2& pose) {
  FrameTransform t;
  t.parent = std::move(parent);
  t.child = std::move(child);
  t.translation = {pose.x, pose.y, 0.0};
  t.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()));
  return t;
}

std::array<FrameTransform, 2> camera_mount_transforms(const CameraMount& mount, const std::string& base,
                                                      const std::string& body, const std::string& optical) {
  FrameTransform on_base;
  on_base.parent = base;
  on_base.child = body;
  on_base.translation = {mount.x_m, mount.y_m, mount.height_m};
  on_base.rotation = quaternion_of(base_from_camera_body(mount));
  FrameTransform optical_axes;
  optical_axes.parent = body;
  optical_axes.child = optical;
  optical_axes.rotation = quaternion_of(camera_body_from_optical());
  return {on_base, optical_axes};
}

}  // namespace robostral
