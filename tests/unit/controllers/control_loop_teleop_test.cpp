// Teleop in the control loop (simulated robot, simulated time): a stream of TeleopCommands drives
// the base through the limits, overrides the chunks, is released after teleop_timeout_s of silence
// with a braking ramp, and never moves the base through an e-stop.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/control_loop.hpp"
#include "tests/integration/controllers/control_loop_rig.hpp"

namespace robostral {
namespace {

using testing::LoopRig;
using testing::SegmentPath;

class ControlLoopTeleop : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(rig_.start().is_ok()); }

  void teleop(const Twist2& twist) {
    command_.seq++;
    command_.twist = twist;
    rig_.io->teleop.write(command_);
  }
  // Streams `twist` at 20 Hz (every 5 ticks) for `duration`.
  void stream(const Twist2& twist, Duration duration) {
    const Timestamp until = rig_.clock.now() + duration;
    int tick = 0;
    while (rig_.clock.now() < until) {
      if (tick++ % 5 == 0) teleop(twist);
      rig_.tick();
    }
  }

  LoopRig rig_{testing::sim_config(SimKinematicsType::kMecanum)};
  TeleopCommand command_;
};

TEST_F(ControlLoopTeleop, DrivesTheBaseFromIdle) {
  stream({0.3, 0.0, 0.4}, seconds(2.0));
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kTeleop);
  EXPECT_NEAR(rig_.loop.last_command().vx, 0.3, 1e-9);
  EXPECT_NEAR(rig_.loop.last_command().wz, 0.4, 1e-9);
  EXPECT_GT(rig_.robot.true_pose().x, 0.2);
  EXPECT_TRUE(LoopRig::has_reason(rig_.transitions(), SafetyReason::kTeleopStarted));
}

TEST_F(ControlLoopTeleop, TooFastACommandIsLimited) {
  const ControllerConfig limits;
  teleop({5.0, 0.0, 9.0});
  rig_.tick();
  // One tick: at most the acceleration limit times the period.
  EXPECT_LE(rig_.loop.last_command().vx, limits.vx.max_acceleration * 0.01 + 1e-9);
  EXPECT_GT(rig_.loop.last_command().vx, 0.0);
  stream({5.0, 0.0, 9.0}, seconds(3.0));
  EXPECT_NEAR(rig_.loop.last_command().vx, limits.vx.max_velocity, 1e-9);
  EXPECT_NEAR(rig_.loop.last_command().wz, limits.wz.max_velocity, 1e-9);
}

TEST_F(ControlLoopTeleop, SilenceReleasesItAndTheBaseBrakesAtTheDecelerationLimit) {
  const ControllerConfig limits;
  stream({0.4, 0.0, 0.0}, seconds(1.5));
  ASSERT_NEAR(rig_.loop.last_command().vx, 0.4, 1e-9);
  rig_.drain();
  // Still held just short of the timeout (the last command arrived at most 40 ms before silence).
  rig_.run_for(millis(400));
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kTeleop);
  EXPECT_NEAR(rig_.loop.last_command().vx, 0.4, 1e-9);
  double previous = rig_.loop.last_command().vx;
  double steepest = 0.0;
  for (int i = 0; i < 100; ++i) {
    rig_.tick();
    steepest = std::max(steepest, previous - rig_.loop.last_command().vx);
    previous = rig_.loop.last_command().vx;
  }
  EXPECT_EQ(rig_.loop.last_command(), Twist2{});
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kIdle);
  EXPECT_LE(steepest, limits.vx.max_deceleration * 0.01 + 1e-9) << "braked harder than the limit";
  EXPECT_GT(steepest, 0.0);
  const auto transitions = rig_.transitions();
  EXPECT_TRUE(LoopRig::has_reason(transitions, SafetyReason::kTeleopReleased));
  EXPECT_TRUE(LoopRig::has_reason(transitions, SafetyReason::kStandstill));
}

TEST_F(ControlLoopTeleop, OverridesChunksAndAFreshChunkResumesAfterRelease) {
  const SegmentPath path(rig_.clock.now(), {{{0.3, 0.0, 0.0}, 20.0}});
  rig_.follow(path, rig_.clock.now() + seconds(1.5));
  ASSERT_EQ(rig_.loop.mode(), ControlMode::kTracking);
  // Teleop turning in place while the planner keeps sending chunks forward: teleop wins.
  const Timestamp until = rig_.clock.now() + seconds(1.5);
  int tick = 0;
  while (rig_.clock.now() < until) {
    if (tick % 5 == 0) teleop({0.0, 0.0, 0.5});
    if (tick % 10 == 0) rig_.send(rig_.plan(path));
    ++tick;
    rig_.tick();
  }
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kTeleop);
  EXPECT_NEAR(rig_.loop.last_command().vx, 0.0, 1e-9);
  EXPECT_NEAR(rig_.loop.last_command().wz, 0.5, 1e-9);
  // Silence, then the planner's next chunk is followed again.
  rig_.run_for(millis(600));
  EXPECT_NE(rig_.loop.mode(), ControlMode::kTeleop);
  rig_.follow(path, rig_.clock.now() + seconds(0.5));
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kTracking);
}

TEST_F(ControlLoopTeleop, EstopWinsAndTeleopNeverClearsIt) {
  stream({0.3, 0.0, 0.0}, seconds(1.0));
  rig_.estop();
  stream({0.3, 0.0, 0.0}, seconds(1.0));
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kEstop);
  EXPECT_EQ(rig_.loop.last_command(), Twist2{});
  rig_.reset();
  rig_.tick();
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kIdle) << "the last teleop command must not restart after a reset";
  stream({0.3, 0.0, 0.0}, seconds(1.0));
  EXPECT_EQ(rig_.loop.mode(), ControlMode::kTeleop);
}

}  // namespace
}  // namespace robostral
