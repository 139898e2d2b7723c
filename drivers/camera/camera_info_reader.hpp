// One CameraInfo sample at start-up, before the io loop runs: the daemon takes the intrinsics of a
// `source: ros2` camera from its driver (daemon/runtime/camera_info_at_start.hpp).
#pragma once

#include <string>

#include "core/camera_model.hpp"
#include "core/status.hpp"
#include "core/time.hpp"
#include "drivers/camera/camera_info_intrinsics.hpp"
#include "drivers/dds/dds_participant.hpp"

namespace robostral {

// Subscribes `topic` (sensor-data QoS: matches the reliable, volatile writers of camera drivers),
// waits at most `timeout` for the first sample and converts it (intrinsics_from_camera_info, from
// the matrices of `image`).
// kUnavailable when none arrives in time (naming how many publishers matched), kInvalidArgument with
// the reason when the sample cannot be used. The calling thread makes the takes; never the io thread's
// loop, which is not running yet.
Result<CameraIntrinsics> read_camera_info_intrinsics(dds::Participant& participant, const std::string& topic,
                                                     const CameraGeometry& configured, CameraInfoImage image,
                                                     Duration timeout);

}  // namespace robostral
