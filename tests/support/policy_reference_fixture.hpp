// Reads the JSON fixtures that tools/policy/make_reference.py writes into tests/data/policy/.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "policy/policy_config.hpp"

namespace robostral::testing {

inline std::string policy_data(const std::string& name) {
  return (std::filesystem::path(ROBOSTRAL_TEST_DATA) / "policy" / name).string();
}

inline nlohmann::json load_json(const std::string& name) {
  std::ifstream in(policy_data(name));
  EXPECT_TRUE(in.good()) << "missing fixture " << policy_data(name)
                         << " (tools/policy/make_reference.py writes it)";
  return nlohmann::json::parse(in);
}

inline std::vector<float> floats(const nlohmann::json& array) {
  return array.get<std::vector<float>>();
}

inline SchedulerConfig scheduler_config(const nlohmann::json& j) {
  SchedulerConfig c;
  c.kind = j.at("kind") == "ddpm" ? SchedulerKind::kDdpm : SchedulerKind::kDdim;
  const std::string schedule = j.at("beta_schedule");
  c.beta_schedule = schedule == "linear"   ? BetaSchedule::kLinear
                    : schedule == "cosine" ? BetaSchedule::kCosine
                                           : BetaSchedule::kSquaredCosine;
  c.train_timesteps = j.at("train_timesteps");
  c.beta_start = j.at("beta_start");
  c.beta_end = j.at("beta_end");
  c.prediction = j.at("prediction") == "sample" ? PredictionType::kSample : PredictionType::kEpsilon;
  c.clip_sample = j.at("clip_sample");
  c.clip_range = j.at("clip_range");
  c.eta = j.at("eta");
  c.inference_steps = j.at("inference_steps");
  return c;
}

// |a - b| within 1e-4, relative for values above 1.
inline void expect_close(const std::vector<float>& actual, const std::vector<float>& expected,
                         const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const double tolerance = 1e-4 * std::max(1.0, std::abs(static_cast<double>(expected[i])));
    ASSERT_NEAR(actual[i], expected[i], tolerance) << what << " element " << i;
  }
}

}  // namespace robostral::testing
