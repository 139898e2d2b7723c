// The intrinsics of a `source: ros2` camera from its driver's CameraInfo, taken once at start-up
// before the runtime is built from the configuration (the policy keeps a pointer to
// camera.geometry, and the recording and the DDS API report it).
#pragma once

#include "drivers/camera/camera_config.hpp"
#include "drivers/dds/dds_participant.hpp"

namespace robostral {

// With camera.source ros2 and no camera.intrinsics in the file: waits up to
// camera.camera_info_timeout_s for one sample on camera_info_topic(camera.topic) and, when it is
// valid for this camera, puts its intrinsics into camera.geometry (an info line names the topic and
// the values). Nothing in time or a CameraInfo that does not fit: a warning with the reason, and the
// default intrinsics stay. Intrinsics in the file always win: the topic is not read.
void take_intrinsics_from_camera_info(CameraConfig& camera, dds::Participant& participant);

}  // namespace robostral
