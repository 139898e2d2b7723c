// The message types compiled from drivers/dds/idl/*.idl by idlc (C, final, no type information),
// under short C++ names, and the topic descriptor of each (DdsType<T>::descriptor()).
#pragma once

#include <dds/dds.h>

#include "builtin_interfaces.h"
#include "diagnostic_msgs.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "px4_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
#include "unitree_api.h"
#include "unitree_go.h"

namespace robostral::dds {

// Every topic type once: X(short C++ name, generated C struct).
#define ROBOSTRAL_DDS_MESSAGE_TYPES(X)                                \
  X(Time, builtin_interfaces_msg_dds__Time_)                          \
  X(Header, std_msgs_msg_dds__Header_)                                \
  X(String, std_msgs_msg_dds__String_)                                \
  X(Bool, std_msgs_msg_dds__Bool_)                                    \
  X(Empty, std_msgs_msg_dds__Empty_)                                  \
  X(Vector3, geometry_msgs_msg_dds__Vector3_)                         \
  X(Twist, geometry_msgs_msg_dds__Twist_)                             \
  X(TwistStamped, geometry_msgs_msg_dds__TwistStamped_)               \
  X(Point, geometry_msgs_msg_dds__Point_)                             \
  X(PointStamped, geometry_msgs_msg_dds__PointStamped_)               \
  X(Quaternion, geometry_msgs_msg_dds__Quaternion_)                   \
  X(Pose, geometry_msgs_msg_dds__Pose_)                               \
  X(PoseStamped, geometry_msgs_msg_dds__PoseStamped_)                 \
  X(PoseWithCovariance, geometry_msgs_msg_dds__PoseWithCovariance_)   \
  X(Transform, geometry_msgs_msg_dds__Transform_)                     \
  X(TransformStamped, geometry_msgs_msg_dds__TransformStamped_)       \
  X(TFMessage, tf2_msgs_msg_dds__TFMessage_)                          \
  X(TwistWithCovariance, geometry_msgs_msg_dds__TwistWithCovariance_) \
  X(Odometry, nav_msgs_msg_dds__Odometry_)                            \
  X(Path, nav_msgs_msg_dds__Path_)                                    \
  X(Image, sensor_msgs_msg_dds__Image_)                               \
  X(CompressedImage, sensor_msgs_msg_dds__CompressedImage_)           \
  X(RegionOfInterest, sensor_msgs_msg_dds__RegionOfInterest_)         \
  X(CameraInfo, sensor_msgs_msg_dds__CameraInfo_)                     \
  X(JointState, sensor_msgs_msg_dds__JointState_)                     \
  X(KeyValue, diagnostic_msgs_msg_dds__KeyValue_)                     \
  X(DiagnosticStatus, diagnostic_msgs_msg_dds__DiagnosticStatus_)     \
  X(DiagnosticArray, diagnostic_msgs_msg_dds__DiagnosticArray_)       \
  X(UnitreeRequest, unitree_api_msg_dds__Request_)                    \
  X(UnitreeResponse, unitree_api_msg_dds__Response_)                  \
  X(SportModeState, unitree_go_msg_dds__SportModeState_)              \
  X(OffboardControlMode, px4_msgs_msg_dds__OffboardControlMode_)      \
  X(TrajectorySetpoint, px4_msgs_msg_dds__TrajectorySetpoint_)        \
  X(VehicleCommand, px4_msgs_msg_dds__VehicleCommand_)                \
  X(VehicleOdometry, px4_msgs_msg_dds__VehicleOdometry_)

template <typename T>
struct DdsType;  // static const dds_topic_descriptor_t* descriptor() for every topic type

#define ROBOSTRAL_DDS_SPECIALISE(alias, c_type)                                  \
  template <>                                                                    \
  struct DdsType<c_type> {                                                       \
    static const dds_topic_descriptor_t* descriptor() { return &c_type##_desc; } \
  };
ROBOSTRAL_DDS_MESSAGE_TYPES(ROBOSTRAL_DDS_SPECIALISE)
#undef ROBOSTRAL_DDS_SPECIALISE

namespace msg {
// NOLINTNEXTLINE(bugprone-macro-parentheses): c_type is a type, which cannot be parenthesised
#define ROBOSTRAL_DDS_ALIAS(alias, c_type) using alias = c_type;
ROBOSTRAL_DDS_MESSAGE_TYPES(ROBOSTRAL_DDS_ALIAS)
#undef ROBOSTRAL_DDS_ALIAS
}  // namespace msg

}  // namespace robostral::dds
