// make_camera: the Camera the `camera` section asks for.
#pragma once

#include <memory>

#include "core/status.hpp"
#include "drivers/camera/camera.hpp"
#include "drivers/camera/camera_config.hpp"

namespace robostral {

namespace dds {
class Participant;
class IoLoop;
}  // namespace dds

// device, gstreamer, file and folder; `sim` frames come from the simulator, which is not a driver,
// so asking for it here is an error, and so is `ros2` (it needs the overload below).
Result<std::unique_ptr<Camera>> make_camera(const CameraConfig& config);

// Also `ros2`: a Ros2ImageCamera on the daemon's DDS participant, its take registered on the io
// loop. Both null (DDS is off) makes `ros2` an error that says so.
Result<std::unique_ptr<Camera>> make_camera(const CameraConfig& config, dds::Participant* participant,
                                            dds::IoLoop* loop);

}  // namespace robostral
