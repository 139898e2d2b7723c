// The diffusion policy with stand-in denoisers: what the network is given (conditioning), how its
// output becomes a chunk, and the geometric fallback on NaN, exception, out-of-limit output and a
// missed deadline, each counted.
#include "policy/diffusion_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "policy/fallback_policy.hpp"
#include "policy/frame_tensor.hpp"
#include "tests/support/policy_test_support.hpp"

namespace robostral {
namespace {

using testing::test_limits;

// Predicts the same clean sample at every step (sample prediction): the sampler then returns it.
class FixedSampleDenoiser : public Denoiser {
 public:
  explicit FixedSampleDenoiser(std::array<float, 3> step) : step_(step) {}
  Status condition(const DiffusionConditioning& c) override {
    last = c;
    ++conditioned;
    return Status::ok();
  }
  Status predict(std::span<const float> noisy, int, std::span<float> out) override {
    for (std::size_t i = 0; i < noisy.size(); ++i) out[i] = step_[i % 3];
    return Status::ok();
  }
  DiffusionConditioning last;
  int conditioned = 0;

 private:
  std::array<float, 3> step_;
};

class NanDenoiser : public FixedSampleDenoiser {
 public:
  NanDenoiser() : FixedSampleDenoiser({0.1f, 0.0f, 0.0f}) {}
  Status predict(std::span<const float> noisy, int t, std::span<float> out) override {
    (void)FixedSampleDenoiser::predict(noisy, t, out);
    out[7] = std::numeric_limits<float>::quiet_NaN();
    return Status::ok();
  }
};

class ThrowingDenoiser : public FixedSampleDenoiser {
 public:
  ThrowingDenoiser() : FixedSampleDenoiser({0.1f, 0.0f, 0.0f}) {}
  Status predict(std::span<const float>, int, std::span<float>) override {
    throw std::runtime_error("CUDA out of memory (simulated)");
  }
};

// Takes 20 ms of simulated time per network call.
class SlowDenoiser : public FixedSampleDenoiser {
 public:
  explicit SlowDenoiser(ManualClock& clock) : FixedSampleDenoiser({0.1f, 0.0f, 0.0f}), clock_(clock) {}
  Status predict(std::span<const float> noisy, int t, std::span<float> out) override {
    clock_.advance(millis(20));
    return FixedSampleDenoiser::predict(noisy, t, out);
  }

 private:
  ManualClock& clock_;
};

PolicyConfig diffusion_config() {
  PolicyConfig config;
  config.kind = "diffusion";
  config.diffusion.scheduler.prediction = PredictionType::kSample;
  config.diffusion.scheduler.inference_steps = 10;
  config.diffusion.image_width = 16;
  config.diffusion.image_height = 12;
  config.diffusion.deadline_s = 0.08;
  return config;
}

FramePtr frame(std::uint64_t id, Timestamp t, const cv::Scalar& bgr = {10, 120, 250}) {
  auto f = std::make_shared<Frame>();
  f->id = id;
  f->capture_time = t;
  f->image = cv::Mat(48, 64, CV_8UC3, bgr);
  return f;
}

struct Scene {
  OdometryHistory history;
  Waypoint waypoint;
  PolicyInput input;

  Scene() {
    // The robot drove 0.5 m forward and turned 0.1 rad between the context frame (t = 1 s) and now (t = 2 s).
    history.push(seconds(1.0), {1.0, 2.0, 0.0});
    history.push(seconds(2.0), {1.5, 2.0, 0.1});
    waypoint.seq = 4;
    waypoint.context_frame_id = 10;
    waypoint.context_time = seconds(1.0);
    waypoint.mode = WaypointMode::kPoint;
    waypoint.u_px = 32.0;
    waypoint.v_px = 36.0;
    waypoint.dx_m = 2.0;
    waypoint.dy_m = 0.5;
    waypoint.dtheta_rad = 0.3;
    input.now = seconds(2.0);
    input.waypoint = &waypoint;
    input.base.stamp = seconds(2.0);
    input.base.pose = {1.5, 2.0, 0.1};
    input.base.twist = {0.4, 0.05, 0.2};
    input.history = &history;
    input.context_frame = frame(10, seconds(1.0));
    input.current_frame = frame(20, seconds(2.0));
  }
};

std::unique_ptr<DiffusionPolicy> make(std::unique_ptr<Denoiser> denoiser, const Clock& clock,
                                      bool holonomic = true,
                                      const PolicyConfig& config = diffusion_config()) {
  RobotDescription robot;
  robot.holonomic = holonomic;
  robot.height_m = 0.9;
  robot.radius_m = 0.3;
  auto policy =
      DiffusionPolicy::create(config, test_limits(), robot, std::nullopt, std::move(denoiser), clock);
  EXPECT_TRUE(policy.is_ok()) << policy.status().to_string();
  return std::move(*policy);
}

GeometricPolicy geometric(bool holonomic = true) {
  RobotDescription robot;
  robot.holonomic = holonomic;
  return GeometricPolicy(diffusion_config(), test_limits(), robot, std::nullopt);
}

TEST(DiffusionPolicy, ConditionsTheNetworkOnWaypointRobotOdometryAndFrames) {
  ManualClock clock(seconds(2.0));
  auto denoiser = std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.0f, 0.0f});
  FixedSampleDenoiser* fake = denoiser.get();
  auto policy = make(std::move(denoiser), clock);
  Scene scene;
  ActionChunk chunk;
  ASSERT_TRUE(policy->plan(scene.input, chunk).is_ok());
  const DiffusionConditioning& c = fake->last;
  EXPECT_EQ(fake->conditioned, 1);
  EXPECT_FLOAT_EQ(c.waypoint[0], 1.0f);  // the pixel lies in the 64x48 context frame
  EXPECT_FLOAT_EQ(c.waypoint[1], 0.5f);
  EXPECT_FLOAT_EQ(c.waypoint[2], 0.75f);
  EXPECT_FLOAT_EQ(c.waypoint[3], 2.0f);
  EXPECT_FLOAT_EQ(c.waypoint[4], 0.5f);
  EXPECT_FLOAT_EQ(c.waypoint[5], 0.3f);
  EXPECT_FLOAT_EQ(c.robot[0], 0.9f);
  EXPECT_FLOAT_EQ(c.robot[1], 0.3f);
  EXPECT_FLOAT_EQ(c.robot[2], 0.5f);  // the platform's maximum vx, vy and ωz (test_limits)
  EXPECT_FLOAT_EQ(c.robot[3], 0.4f);
  EXPECT_FLOAT_EQ(c.robot[4], 1.5f);
  EXPECT_NEAR(c.odometry[0], 0.5, 1e-6);  // the base now, seen from the base at the context frame
  EXPECT_NEAR(c.odometry[1], 0.0, 1e-6);
  EXPECT_NEAR(c.odometry[2], 0.1, 1e-6);
  EXPECT_FLOAT_EQ(c.odometry[3], 0.4f);  // the measured velocity the chunk starts from
  EXPECT_FLOAT_EQ(c.odometry[4], 0.05f);
  EXPECT_FLOAT_EQ(c.odometry[5], 0.2f);
  EXPECT_EQ(c.context_image.size(), 3u * 16u * 12u);
  EXPECT_EQ(c.current_image.size(), 3u * 16u * 12u);
  EXPECT_EQ(chunk.t0, seconds(2.0));  // the current frame's time
}

TEST(DiffusionPolicy, DisplacementWaypointsAreNotVisible) {
  ManualClock clock(seconds(2.0));
  auto denoiser = std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.0f, 0.0f});
  FixedSampleDenoiser* fake = denoiser.get();
  auto policy = make(std::move(denoiser), clock);
  Scene scene;
  scene.waypoint.mode = WaypointMode::kDisplacement;
  ActionChunk chunk;
  ASSERT_TRUE(policy->plan(scene.input, chunk).is_ok());
  EXPECT_FLOAT_EQ(fake->last.waypoint[0], 0.0f);
  EXPECT_FLOAT_EQ(fake->last.waypoint[1], 0.0f);
  EXPECT_FLOAT_EQ(fake->last.waypoint[3], 2.0f);
}

TEST(DiffusionPolicy, IncrementalStepsComposeIntoTheChunk) {
  ManualClock clock(seconds(2.0));
  // Each step: 0.2 · 0.05 m forward and 0.1 · 0.1 rad: 30 steps make an arc of 0.3 m and 0.3 rad.
  auto policy = make(std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.0f, 0.1f}), clock);
  Scene scene;
  ActionChunk chunk;
  ASSERT_TRUE(policy->plan(scene.input, chunk).is_ok());
  ASSERT_EQ(chunk.count, 30u);
  EXPECT_EQ(chunk.dt, seconds(1.0) / 30);
  const Pose2 end = chunk.poses[29];
  EXPECT_NEAR(end.theta, 0.3, 1e-5);
  Pose2 expected;
  for (int i = 0; i < 30; ++i) expected = expected * Pose2{0.01, 0.0, 0.01};
  EXPECT_NEAR(end.x, expected.x, 1e-5);
  EXPECT_NEAR(end.y, expected.y, 1e-5);
}

TEST(DiffusionPolicy, RelativeToT0StepsAreThePosesThemselves) {
  ManualClock clock(seconds(2.0));
  PolicyConfig config = diffusion_config();
  config.diffusion.action_steps = ActionSteps::kRelativeToT0;
  auto policy = make(std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.1f, 0.0f}), clock,
                     true, config);
  Scene scene;
  ActionChunk chunk;
  ASSERT_TRUE(policy->plan(scene.input, chunk).is_ok());
  // Every pose is (0.01, 0.005): a chunk that holds still after its first step.
  EXPECT_NEAR(chunk.poses[29].x, 0.01, 1e-6);
  EXPECT_NEAR(chunk.poses[29].y, 0.005, 1e-6);
}

TEST(DiffusionPolicy, DifferentialPlatformsGetNoLateralStep) {
  ManualClock clock(seconds(2.0));
  auto policy =
      make(std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.15f, 0.1f}), clock, false);
  Scene scene;
  ActionChunk chunk;
  ASSERT_TRUE(policy->plan(scene.input, chunk).is_ok());
  for (std::size_t i = 0; i < chunk.count; ++i) EXPECT_NEAR(step_twist(chunk, i).vy, 0.0, 1e-9);
  EXPECT_NEAR(chunk.poses[29].theta, 0.3, 1e-5);
}

// The network is told a differential base cannot slide, whatever the vy limit and the measured vy.
TEST(DiffusionPolicy, DifferentialPlatformsAreConditionedWithoutLateralMotion) {
  ManualClock clock(seconds(2.0));
  auto denoiser = std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.0f, 0.0f});
  FixedSampleDenoiser* fake = denoiser.get();
  auto policy = make(std::move(denoiser), clock, false);
  Scene scene;
  ActionChunk chunk;
  ASSERT_TRUE(policy->plan(scene.input, chunk).is_ok());
  EXPECT_FLOAT_EQ(fake->last.robot[3], 0.0f);
  EXPECT_FLOAT_EQ(fake->last.odometry[4], 0.0f);
  EXPECT_FLOAT_EQ(fake->last.robot[2], 0.5f);
}

struct FallbackCase {
  const char* name;
  std::function<std::unique_ptr<Denoiser>(ManualClock&)> make_denoiser;
  std::uint64_t PolicyCounters::*counter;
};

TEST(FallbackPolicy, FallsBackToTheGeometricPolicyAndCountsWhy) {
  const FallbackCase cases[] = {
      {"NaN", [](ManualClock&) { return std::make_unique<NanDenoiser>(); },
       &PolicyCounters::fallback_invalid},
      {"exception", [](ManualClock&) { return std::make_unique<ThrowingDenoiser>(); },
       &PolicyCounters::fallback_exception},
      {"lateness", [](ManualClock& c) { return std::make_unique<SlowDenoiser>(c); },
       &PolicyCounters::fallback_late},
      {"too fast",  // 0.9 · 0.05 m per 1/30 s = 1.35 m/s, far beyond 0.5 m/s · 1.25
       [](ManualClock&) {
         return std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.9f, 0.0f, 0.0f});
       },
       &PolicyCounters::fallback_invalid},
  };
  for (const FallbackCase& c : cases) {
    ManualClock clock(seconds(2.0));
    FallbackPolicy policy(make(c.make_denoiser(clock), clock), geometric());
    Scene scene;
    scene.waypoint.mode = WaypointMode::kDisplacement;
    ActionChunk chunk;
    ActionChunk expected;
    const Status s = policy.plan(scene.input, chunk);
    EXPECT_TRUE(s.is_ok()) << c.name << ": " << s.to_string();
    EXPECT_EQ(policy.counters().*(c.counter), 1u) << c.name;
    EXPECT_EQ(policy.counters().fallbacks(), 1u) << c.name;
    EXPECT_EQ(policy.counters().geometric_chunks, 1u) << c.name;
    EXPECT_EQ(policy.counters().primary_chunks, 0u) << c.name;
    EXPECT_FALSE(policy.last_fallback_reason().empty());
    // The published chunk is exactly the geometric one.
    ASSERT_TRUE(geometric().plan(scene.input, expected).is_ok());
    ASSERT_EQ(chunk.count, expected.count);
    EXPECT_EQ(chunk.poses[chunk.count - 1], expected.poses[expected.count - 1]) << c.name;
  }
}

TEST(FallbackPolicy, UsesThePrimaryWhenItWorksAndStopsWithoutItForStop) {
  ManualClock clock(seconds(2.0));
  FallbackPolicy policy(
      make(std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.0f, 0.0f}), clock),
      geometric());
  Scene scene;
  ActionChunk chunk;
  ASSERT_TRUE(policy.plan(scene.input, chunk).is_ok());
  EXPECT_EQ(policy.counters().primary_chunks, 1u);
  scene.waypoint.mode = WaypointMode::kStop;
  ASSERT_TRUE(policy.plan(scene.input, chunk).is_ok());
  EXPECT_EQ(policy.counters().stop_chunks, 1u);
  EXPECT_EQ(policy.counters().fallbacks(), 0u);
}

TEST(FallbackPolicy, MissingContextFrameFallsBackAndSaysWhy) {
  ManualClock clock(seconds(2.0));
  FallbackPolicy policy(
      make(std::make_unique<FixedSampleDenoiser>(std::array<float, 3>{0.2f, 0.0f, 0.0f}), clock),
      geometric());
  Scene scene;
  scene.waypoint.mode = WaypointMode::kDisplacement;
  scene.input.context_frame = nullptr;
  ActionChunk chunk;
  ASSERT_TRUE(policy.plan(scene.input, chunk).is_ok());
  EXPECT_EQ(policy.counters().fallback_other, 1u);
  EXPECT_NE(policy.last_fallback_reason().find("frame store"), std::string::npos);
}

TEST(FrameTensor, ResizesConvertsToRgbAndNormalises) {
  FrameTensor tensor(4, 2, {0.5, 0.5, 0.5}, {0.25, 0.5, 1.0});
  const cv::Mat image(6, 12, CV_8UC3, cv::Scalar(0, 51, 255));  // BGR: blue 0, green 51, red 255
  std::vector<float> out;
  ASSERT_TRUE(tensor.convert(image, out).is_ok());
  ASSERT_EQ(out.size(), 3u * 4u * 2u);
  EXPECT_NEAR(out[0], (1.0 - 0.5) / 0.25, 1e-6);  // R plane first
  EXPECT_NEAR(out[8], (0.2 - 0.5) / 0.5, 1e-6);   // then G
  EXPECT_NEAR(out[16], (0.0 - 0.5) / 1.0, 1e-6);  // then B
  EXPECT_FALSE(tensor.convert(cv::Mat(4, 4, CV_8UC1), out).is_ok());
}

}  // namespace
}  // namespace robostral
