// ReplayPlatform: the robot as a recording saw it, for replaying the controller open loop. read()
// reports the recorded measured body twist of the current tick (so the control loop integrates the
// recorded odometry); write() keeps the command for comparison. The kinematics, when the recorded
// platform has wheel kinematics, come from the platform that owns them (kept alive by the caller).
#pragma once

#include "controllers/kinematics.hpp"
#include "controllers/platform_interface.hpp"

namespace robostral::recording {

class ReplayPlatform final : public Platform {
 public:
  ReplayPlatform(PlatformCapabilities capabilities, const Kinematics* kinematics)
      : capabilities_(std::move(capabilities)), kinematics_(kinematics) {}

  // The next tick's feedback: the recorded measured twist.
  void set_measured(const Twist2& measured) { measured_ = measured; }
  const Twist2& last_command() const { return command_; }

  Status configure() override { return Status::ok(); }
  Status activate() override { return Status::ok(); }
  Status read(Timestamp now, PlatformFeedback& feedback) override {
    feedback = PlatformFeedback{};
    feedback.stamp = now;
    feedback.has_body_twist = true;
    feedback.body_twist = measured_;
    return Status::ok();
  }
  Status write(Timestamp /*now*/, const PlatformCommand& command) override {
    command_ = command.body;
    return Status::ok();
  }
  Status deactivate() override {
    command_ = {};
    return Status::ok();
  }
  const PlatformCapabilities& capabilities() const override { return capabilities_; }
  const Kinematics* kinematics() const override { return kinematics_; }

 private:
  PlatformCapabilities capabilities_;
  const Kinematics* kinematics_;
  Twist2 measured_;
  Twist2 command_;
};

}  // namespace robostral::recording
