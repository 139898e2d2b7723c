// FrameTransform: a rigid transform between two named frames, as tf carries it
// (geometry_msgs/TransformStamped less the stamp), and the robot's transforms built from the
// project's types: the base in the odometry frame, the camera on the base. One source for the DDS
// API's /tf and /tf_static and the recorder's copies of them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/camera_model.hpp"
#include "core/se2.hpp"

namespace robostral {

struct FrameTransform {
  std::string parent;  // header.frame_id
  std::string child;   // child_frame_id: its origin and axes are expressed in `parent`
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

// A planar pose as a transform: z = 0, the yaw about z.
FrameTransform planar_transform(std::string parent, std::string child, const Pose2& pose);

// The camera on the base from its mount: base → body (camera_link: at the optical centre, x along
// the optical axis) and body → optical frame (x right, y down, z along the axis), the frames
// CameraModel projects through.
std::array<FrameTransform, 2> camera_mount_transforms(const CameraMount& mount, const std::string& base,
                                                      const std::string& body, const std::string& optical);

}  // namespace robostral
