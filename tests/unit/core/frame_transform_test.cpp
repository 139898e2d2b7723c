// The robot's tf transforms (core/frame_transform.hpp) agree with the camera model the policy projects
// through: a pixel's ray through base → camera_link → optical frame is CameraModel's ray, and the
// optical frame's rotation is the one ROS's camera drivers publish.
#include "core/frame_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace robostral {
namespace {

Eigen::Isometry3d isometry(const FrameTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = t.rotation.toRotationMatrix();
  out.translation() = t.translation;
  return out;
}

TEST(FrameTransform, APlanarPoseIsATranslationAndAYawAboutZ) {
  const FrameTransform t = planar_transform("odom", "base_link", {1.0, -2.0, std::numbers::pi / 2.0});
  EXPECT_EQ(t.parent, "odom");
  EXPECT_EQ(t.child, "base_link");
  EXPECT_EQ(t.translation, Eigen::Vector3d(1.0, -2.0, 0.0));
  EXPECT_NEAR(t.rotation.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(t.rotation.z(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(t.rotation.x(), 0.0);
  EXPECT_EQ(t.rotation.y(), 0.0);
}

TEST(FrameTransform, TheOpticalFrameIsRosCameraConvention) {
  const auto t = camera_mount_transforms(CameraMount{}, "base_link", "camera_link", "camera_optical_frame");
  EXPECT_EQ(t[0].parent, "base_link");
  EXPECT_EQ(t[0].child, "camera_link");
  EXPECT_EQ(t[1].parent, "camera_link");
  EXPECT_EQ(t[1].child, "camera_optical_frame");
  // x right, y down, z forward: q = (-0.5, 0.5, -0.5, 0.5), as `static_transform_publisher` is given it.
  EXPECT_NEAR(t[1].rotation.x(), -0.5, 1e-15);
  EXPECT_NEAR(t[1].rotation.y(), 0.5, 1e-15);
  EXPECT_NEAR(t[1].rotation.z(), -0.5, 1e-15);
  EXPECT_NEAR(t[1].rotation.w(), 0.5, 1e-15);
  EXPECT_EQ(t[1].translation, Eigen::Vector3d::Zero());
}

TEST(FrameTransform, APixelsRayThroughTheMountIsTheCameraModelsRay) {
  CameraGeometry geometry;
  geometry.mount = {0.55, 0.3, 0.05, 0.2, 0.12, -0.04};  // height, pitch, roll, yaw, x, y
  const Result<CameraModel> model = CameraModel::create(geometry);
  ASSERT_TRUE(model) << model.status().message();
  const auto t = camera_mount_transforms(geometry.mount, "base_link", "camera_link", "camera_optical_frame");
  const Eigen::Isometry3d base_from_optical = isometry(t[0]) * isometry(t[1]);
  EXPECT_TRUE(base_from_optical.translation().isApprox(model->optical_centre(), 1e-12));
  const CameraIntrinsics& in = geometry.intrinsics;
  for (const auto& [u, v] : {std::pair{in.cx, in.cy}, std::pair{10.0, 20.0}, std::pair{600.0, 450.0}}) {
    const Eigen::Vector3d in_optical =
        Eigen::Vector3d((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0).normalized();
    const Eigen::Vector3d ray = base_from_optical.linear() * in_optical;
    EXPECT_TRUE(ray.isApprox(model->ray_in_base(u, v), 1e-12)) << u << ", " << v;
  }
  EXPECT_NEAR(t[0].rotation.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace robostral
