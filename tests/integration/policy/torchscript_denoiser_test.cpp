// The TorchScript backend against the Python reference (tools/policy/make_reference.py): one
// forward pass of the reference DiT, a whole DDIM sampling with it, and the diffusion policy
// producing a valid chunk from camera frames with it. Skips, saying why, in builds without libtorch.
#include "policy/torchscript_denoiser.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "policy/diffusion_policy.hpp"
#include "policy/diffusion_sampler.hpp"
#include "tests/support/policy_reference_fixture.hpp"
#include "tests/support/policy_test_support.hpp"

namespace robostral {
namespace {

using testing::expect_close;
using testing::floats;
using testing::load_json;
using testing::policy_data;

#define REQUIRE_TORCH()                                                                                     \
  if (!TorchScriptDenoiser::available()) {                                                                  \
    GTEST_SKIP() << "built without libtorch (install libtorch-dev, scripts/packages.txt, and reconfigure)"; \
  }

std::unique_ptr<TorchScriptDenoiser> load_reference() {
  TorchScriptOptions options;
  options.path = policy_data("reference_dit.pt");
  options.poses = 30;
  auto denoiser = TorchScriptDenoiser::load(options);
  EXPECT_TRUE(denoiser.is_ok()) << denoiser.status().to_string();
  return denoiser.is_ok() ? std::move(*denoiser) : nullptr;
}

DiffusionConditioning reference_conditioning(const nlohmann::json& inputs, int width, int height) {
  DiffusionConditioning c;
  const auto copy = [](const nlohmann::json& from, auto& to) {
    const std::vector<float> v = floats(from.at("data"));
    ASSERT_EQ(v.size(), to.size());
    std::copy(v.begin(), v.end(), to.begin());
  };
  copy(inputs.at("waypoint"), c.waypoint);
  copy(inputs.at("robot"), c.robot);
  copy(inputs.at("odometry"), c.odometry);
  c.image_width = width;
  c.image_height = height;
  c.context_image = floats(inputs.at("context_image").at("data"));
  c.current_image = floats(inputs.at("current_image").at("data"));
  return c;
}

TEST(TorchScriptDenoiser, ReferenceNetworkMatchesPython) {
  REQUIRE_TORCH();
  const nlohmann::json fixture = load_json("network_reference.json");
  auto denoiser = load_reference();
  ASSERT_TRUE(denoiser);
  const auto& inputs = fixture.at("inputs");
  ASSERT_TRUE(
      denoiser
          ->condition(reference_conditioning(inputs, fixture.at("image_width"), fixture.at("image_height")))
          .is_ok());
  const std::vector<float> noisy = floats(inputs.at("noisy_actions").at("data"));
  std::vector<float> out(noisy.size());
  const float timestep = floats(inputs.at("timestep").at("data")).at(0);
  const Status s = denoiser->forward(noisy, timestep, out);
  ASSERT_TRUE(s.is_ok()) << s.to_string();
  expect_close(out, floats(fixture.at("output").at("data")), "network output");
}

// A whole DDIM sampling with `denoiser`, conditioned already, from the fixture's x_init and config
// (its scheduler); the fixture's "result" is Python's. Returns the network calls made.
std::size_t expect_sampling_like_python(Denoiser& denoiser, const nlohmann::json& fixture, const char* what) {
  auto scheduler = NoiseScheduler::create(testing::scheduler_config(fixture.at("config")));
  EXPECT_TRUE(scheduler.is_ok());
  if (!scheduler.is_ok()) return 0;
  DiffusionSampler sampler(std::move(*scheduler), 90);
  std::vector<float> x = floats(fixture.at("x_init"));
  GaussianNoise rng(1);  // deterministic DDIM draws none
  const Status s = sampler.sample(denoiser, x, rng, nullptr, 0);
  EXPECT_TRUE(s.is_ok()) << s.to_string();
  expect_close(x, floats(fixture.at("result")), what);
  return sampler.network_calls();
}

TEST(TorchScriptDenoiser, DdimSamplingWithTheReferenceNetworkMatchesPython) {
  REQUIRE_TORCH();
  const nlohmann::json network = load_json("network_reference.json");
  const nlohmann::json fixture = load_json("sampler_reference.json");
  auto denoiser = load_reference();
  ASSERT_TRUE(denoiser);
  ASSERT_TRUE(denoiser
                  ->condition(reference_conditioning(network.at("inputs"), network.at("image_width"),
                                                     network.at("image_height")))
                  .is_ok());
  EXPECT_EQ(expect_sampling_like_python(*denoiser, fixture, "sampled actions"), 10u);
}

// The shipped model (models/policy/, the trained diffusion policy) gives Python's chunk for fixed
// inputs and initial noise (tools/policy/make_shipped_fixture.py), through the whole DDIM sampling.
TEST(TorchScriptDenoiser, ShippedModelSamplesTheChunkPythonSamples) {
  REQUIRE_TORCH();
  const nlohmann::json fixture = load_json("shipped_model_reference.json");
  TorchScriptOptions options;
  options.path = std::string(ROBOSTRAL_TEST_DATA) + "/../../models/policy/model.pt";
  options.poses = 30;
  auto denoiser = TorchScriptDenoiser::load(options);
  ASSERT_TRUE(denoiser.is_ok()) << denoiser.status().to_string();
  ASSERT_TRUE((*denoiser)
                  ->condition(reference_conditioning(fixture.at("inputs"), fixture.at("image_width"),
                                                     fixture.at("image_height")))
                  .is_ok());
  expect_sampling_like_python(**denoiser, fixture, "the shipped model's sampled actions");
}

TEST(TorchScriptDenoiser, PolicyTurnsFramesIntoAValidChunkWithTheReferenceModel) {
  REQUIRE_TORCH();
  PolicyConfig config;
  config.kind = "diffusion";
  config.diffusion.image_width = 32;
  config.diffusion.image_height = 32;
  config.diffusion.action_scale = {0.01, 0.01, 0.02};  // untrained weights: keep the steps small
  config.diffusion.deadline_s = 60.0;                  // correctness here, not speed
  RobotDescription robot;
  robot.holonomic = false;
  MonotonicClock clock;
  auto policy =
      DiffusionPolicy::create(config, testing::test_limits(), robot, std::nullopt, load_reference(), clock);
  ASSERT_TRUE(policy.is_ok()) << policy.status().to_string();

  OdometryHistory history;
  const Timestamp t = clock.now();
  history.push(t - seconds(1.0), {});
  history.push(t, {0.3, 0.0, 0.0});
  Waypoint wp;
  wp.mode = WaypointMode::kPoint;
  wp.context_time = t - seconds(1.0);
  wp.u_px = 320.0;
  wp.v_px = 400.0;
  wp.dx_m = 1.5;
  auto make_frame = [](std::uint64_t id, Timestamp at) {
    auto f = std::make_shared<Frame>();
    f->id = id;
    f->capture_time = at;
    f->image = cv::Mat(480, 640, CV_8UC3, cv::Scalar(30, 90, 200));
    cv::circle(f->image, {320, 400}, 40, cv::Scalar(255, 255, 255), -1);
    return f;
  };
  PolicyInput input;
  input.now = t;
  input.waypoint = &wp;
  input.base.stamp = t;
  input.base.pose = {0.3, 0.0, 0.0};
  input.history = &history;
  input.context_frame = make_frame(1, t - seconds(1.0));
  input.current_frame = make_frame(2, t);
  ActionChunk chunk;
  const Status s = (*policy)->plan(input, chunk);
  ASSERT_TRUE(s.is_ok()) << s.to_string();
  EXPECT_EQ(chunk.count, 30u);
  EXPECT_EQ(chunk.t0, t);
  for (std::size_t i = 0; i < chunk.count; ++i) EXPECT_NEAR(step_twist(chunk, i).vy, 0.0, 1e-9);
}

TEST(TorchScriptDenoiser, AMissingModelFileNamesTheFileAndTheKey) {
  REQUIRE_TORCH();
  TorchScriptOptions options;
  options.path = "/nonexistent/model.pt";
  auto denoiser = TorchScriptDenoiser::load(options);
  ASSERT_FALSE(denoiser.is_ok());
  EXPECT_NE(denoiser.status().message().find("/nonexistent/model.pt"), std::string::npos);
  EXPECT_NE(denoiser.status().message().find("policy.diffusion.model_path"), std::string::npos);
}

// A model trained for the earlier contract would fail at every call; it is refused at start-up.
TEST(TorchScriptDenoiser, AModelOfAnotherContractIsRefusedAtLoad) {
  REQUIRE_TORCH();
  TorchScriptOptions options;
  options.path = policy_data("older_contract.pt");
  auto denoiser = TorchScriptDenoiser::load(options);
  ASSERT_FALSE(denoiser.is_ok());
  EXPECT_NE(denoiser.status().message().find("older_contract.pt"), std::string::npos);
  EXPECT_NE(denoiser.status().message().find("'robostral-policy-model/1', not robostral-policy-model/2"),
            std::string::npos)
      << denoiser.status().to_string();
}

TEST(TorchScriptDenoiser, WithoutLibtorchLoadingSaysHowToGetIt) {
  if (TorchScriptDenoiser::available()) GTEST_SKIP() << "this build has libtorch";
  TorchScriptOptions options;
  options.path = policy_data("reference_dit.pt");
  auto denoiser = TorchScriptDenoiser::load(options);
  ASSERT_FALSE(denoiser.is_ok());
  EXPECT_NE(denoiser.status().message().find("libtorch-dev"), std::string::npos);
}

}  // namespace
}  // namespace robostral
