// `robostral-sim eval --vlm` as a user runs it (the binary) against a scripted OpenAI-compatible
// server written for the test (tests/support/scripted_vlm.hpp), never the expert: in each answer
// format the planner's parser maps the script's point to the target the test works out from the
// camera; a server that always says STOP, answers garbage, answers past the planner's time-out or
// is not there gives the figures and per-episode outcome counts those answers imply, in teleport and
// full mode, the maps mark the failed calls, a slow server's latency is the simulated one, and bad
// options exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/camera_model.hpp"
#include "daemon/config/daemon_config.hpp"
#include "planner/qwen_smart_resize.hpp"
#include "sim/render/episode_map.hpp"
#include "sim/vlm_run/vlm_teleport_episode.hpp"
#include "sim/world/episode.hpp"
#include "sim/world/scene_loader.hpp"
#include "tests/support/fake_openai_server.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/scratch_files.hpp"
#include "tests/support/scripted_vlm.hpp"

namespace robostral::sim {
namespace {

namespace fs = std::filesystem;
using planner::testing::completion;
using planner::testing::FakeOpenAiServer;
using planner::testing::FakeReply;
using planner::testing::image_count;
using planner::testing::point_answer;
using robostral::testing::CommandRun;
using robostral::testing::read_file_bytes;
using robostral::testing::scratch_path;

constexpr double kU = 0.5;  // the scripted point: the middle column, well below the horizon
constexpr double kV = 0.85;
const cv::Size kSent{640, 480};  // the default camera, sent at its native size

CommandRun eval(const std::string& arguments) {
  return robostral::testing::run_command(std::string(ROBOSTRAL_SIM) +
                                         " eval --episodes 1 --scene apartment " + "--seed 1 " + arguments);
}

std::vector<nlohmann::json> lines_of(const fs::path& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// A configuration whose planner gives up on a call after 0.3 s, without retries.
fs::path short_timeout_config() {
  fs::path path = scratch_path("eval_vlm_config") += ".yaml";
  std::ofstream(path) << "planner:\n  timeout_s: 0.3\n  max_retries: 0\n";
  return path;
}

// The episode as episodes.jsonl reports it (start, robot), for the camera it was rendered with.
Episode reported_episode(const nlohmann::json& line) {
  Episode e;
  e.scene = line["scene"].get<std::string>();
  e.start = {line["start"][0].get<double>(), line["start"][1].get<double>(), line["start"][2].get<double>()};
  e.robot.height_m = line["robot"]["height_m"].get<double>();
  e.robot.radius_m = line["robot"]["radius_m"].get<double>();
  e.robot.camera_height_m = line["robot"]["camera_height_m"].get<double>();
  e.robot.camera_pitch_rad = line["robot"]["camera_pitch_rad"].get<double>();
  return e;
}

// The normalised point the planner reads from point_answer in `format` (Qwen2.5-VL's whole pixels).
std::pair<double, double> read_back(OutputFormat format) {
  if (format != OutputFormat::kQwen25Vl) return {kU, kV};
  const PlannerConfig defaults;
  const cv::Size r = *planner::qwen_smart_resize(kSent, defaults.qwen_factor, defaults.qwen_min_pixels,
                                                 defaults.qwen_max_pixels);
  return {std::round(kU * r.width) / r.width, std::round(kV * r.height) / r.height};
}

std::uint64_t outcome(const nlohmann::json& line, const std::string& key) {
  return line["vlm_outcomes"][key].get<std::uint64_t>();
}
std::uint64_t rejected(const nlohmann::json& line, const std::string& reason) {
  return line["vlm_outcomes"]["rejected"][reason].get<std::uint64_t>();
}

// Whether the map has a pixel of `colour` within `radius` pixels of scene point p.
bool marked_near(const fs::path& png, const Eigen::Vector2d& p, const cv::Scalar& colour, int radius = 14) {
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  const Result<Scene> scene = load_named_scene("apartment");
  if (image.empty() || !scene) return false;
  const cv::Point c = map_scale_for(*scene).to_pixel_rounded(p);
  for (int y = c.y - radius; y <= c.y + radius; ++y)
    for (int x = c.x - radius; x <= c.x + radius; ++x) {
      if (x < 0 || y < 0 || x >= image.cols || y >= image.rows) continue;
      const cv::Vec3b px = image.at<cv::Vec3b>(y, x);
      if (px[0] == colour[0] && px[1] == colour[1] && px[2] == colour[2]) return true;
    }
  return false;
}

class EvalVlmFormat : public ::testing::TestWithParam<std::pair<std::string, OutputFormat>> {};

// Three points, then STOP: four calls, all accepted, three waypoints, the first one where the
// camera puts the scripted pixel on the floor in front of the start.
TEST_P(EvalVlmFormat, ThePlannersParserReadsTheScriptsPointsInTheFormat) {
  const auto [name, format] = GetParam();
  FakeOpenAiServer server([format = format](std::size_t k, const std::string& body) {
    if (k >= 3) return FakeReply{200, completion("STOP")};
    return FakeReply{200, completion(point_answer(format, kU, kV, image_count(body), kSent))};
  });
  const fs::path out = scratch_path("eval_vlm_" + name);
  const CommandRun run = eval("--mode teleport --vlm " + server.url() +
                              " --vlm-model scripted-nav --format " + name + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::json> lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  const nlohmann::json& line = lines[0];
  EXPECT_EQ(line["stop_reason"], "stop");
  EXPECT_EQ(line["vlm_calls"], 4);
  EXPECT_EQ(outcome(line, "waypoints"), 4u);
  EXPECT_TRUE(line["failed_calls"].empty());
  ASSERT_EQ(line["waypoints"].size(), 3u);

  const Episode episode = reported_episode(line);
  DaemonConfig defaults = *parse_config("{}", "(defaults)");
  const Result<CameraModel> camera = CameraModel::create(vlm_episode_camera(episode, defaults));
  ASSERT_TRUE(camera);
  const auto [u, v] = read_back(format);
  const GroundHit hit = camera->pixel_to_ground(u * kSent.width, v * kSent.height);
  ASSERT_TRUE(hit.ok());
  const Eigen::Vector2d expected = episode.start.transform(hit.point);
  EXPECT_NEAR(line["waypoints"][0][0].get<double>(), expected.x(), 1e-6);
  EXPECT_NEAR(line["waypoints"][0][1].get<double>(), expected.y(), 1e-6);

  // What the planner sent: the model named, the history growing by one image a call, and the
  // structured output only with the native format.
  const auto requests = server.requests();
  ASSERT_EQ(requests.size(), 4u);
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const nlohmann::json body = nlohmann::json::parse(requests[k].body);
    EXPECT_EQ(body["model"], "scripted-nav");
    EXPECT_EQ(image_count(requests[k].body), static_cast<int>(k) + 1);
    EXPECT_EQ(body.contains("response_format"), format == OutputFormat::kNative);
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Formats, EvalVlmFormat,
                         ::testing::Values(std::pair{std::string("native"), OutputFormat::kNative},
                                           std::pair{std::string("molmo"), OutputFormat::kMolmo},
                                           std::pair{std::string("molmo2"), OutputFormat::kMolmo2},
                                           std::pair{std::string("qwen2_5_vl"), OutputFormat::kQwen25Vl}),
                         [](const ::testing::TestParamInfo<EvalVlmFormat::ParamType>& param) {
                           return param.param.first;
                         });

TEST(EvalVlm, AServerThatAlwaysSaysStopGoesNowhereInBothModes) {
  FakeOpenAiServer server([](std::size_t) { return FakeReply{200, completion("STOP")}; });
  const fs::path out = scratch_path("eval_vlm_stop");
  const CommandRun run = eval("--mode both --time-limit 20 --vlm " + server.url() + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::json> lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 2u);  // teleport, then full
  for (const nlohmann::json& line : lines) {
    SCOPED_TRACE(line["mode"].get<std::string>());
    EXPECT_EQ(line["stop_reason"], "stop");
    EXPECT_EQ(line["vlm_calls"], 1);
    EXPECT_EQ(outcome(line, "waypoints"), 1u);
    EXPECT_FALSE(line["metrics"]["success"].get<bool>());
    EXPECT_LT(line["metrics"]["path_length_m"].get<double>(), 0.05);
    EXPECT_GT(line["metrics"]["navigation_error_m"].get<double>(), 3.0);  // the sampler's routes are over 4 m
  }
  const std::string table = read_file_bytes(out / "summary.txt");
  EXPECT_NE(table.find("teleport                  1     "), std::string::npos) << table;
  fs::remove_all(out);
}

TEST(EvalVlm, GarbageIsRejectedOnEveryCallAndMarkedOnTheMap) {
  FakeOpenAiServer server([](std::size_t) {
    return FakeReply{200, completion("the robot should go somewhere")};
  });
  const fs::path out = scratch_path("eval_vlm_garbage");
  const CommandRun run =
      eval("--mode both --max-calls 5 --time-limit 8 --vlm " + server.url() + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::json> lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  const nlohmann::json& teleport = lines[0];
  EXPECT_EQ(teleport["stop_reason"], "call limit");
  EXPECT_EQ(teleport["vlm_calls"], 5);
  EXPECT_EQ(rejected(teleport, "unparsable"), 5u);
  EXPECT_EQ(outcome(teleport, "waypoints"), 0u);
  EXPECT_EQ(teleport["metrics"]["path_length_m"].get<double>(), 0.0);
  ASSERT_EQ(teleport["failed_calls"].size(), 5u);
  EXPECT_EQ(teleport["failed_calls"][0][2], "rejected:unparsable");
  const Eigen::Vector2d start(teleport["start"][0].get<double>(), teleport["start"][1].get<double>());
  EXPECT_TRUE(marked_near(out / "teleport-0.png", start, map_colour::kRejectedCall));

  const nlohmann::json& full = lines[1];
  EXPECT_EQ(full["stop_reason"], "timeout");  // the episode's time limit: no answer ever stopped it
  const std::uint64_t calls = full["vlm_calls"].get<std::uint64_t>();
  EXPECT_GE(calls, 2u);
  EXPECT_EQ(rejected(full, "unparsable") + outcome(full, "unanswered"), calls);
  EXPECT_EQ(outcome(full, "waypoints"), 0u);
  EXPECT_LT(full["metrics"]["path_length_m"].get<double>(), 0.05);
  EXPECT_NE(read_file_bytes(out / "summary.txt").find("rejected 5 (unparsable 5)"), std::string::npos)
      << read_file_bytes(out / "summary.txt");
  fs::remove_all(out);
}

TEST(EvalVlm, AnswersPastThePlannersTimeoutCountAsTimeouts) {
  FakeOpenAiServer server([](std::size_t) { return FakeReply{200, completion("STOP"), 1500}; });
  const fs::path config = short_timeout_config();
  const fs::path out = scratch_path("eval_vlm_slow");
  const CommandRun run = eval("--mode both --max-calls 3 --time-limit 6 --config " + config.string() +
                              " --vlm " + server.url() + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::json> lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["stop_reason"], "call limit");
  EXPECT_EQ(outcome(lines[0], "timeouts"), 3u);
  EXPECT_EQ(lines[0]["failed_calls"][0][2], "timeout");
  const Eigen::Vector2d start(lines[0]["start"][0].get<double>(), lines[0]["start"][1].get<double>());
  EXPECT_TRUE(marked_near(out / "teleport-0.png", start, map_colour::kFailedCall));
  const nlohmann::json& full = lines[1];
  EXPECT_EQ(full["stop_reason"], "timeout");
  EXPECT_GE(outcome(full, "timeouts"), 1u);
  EXPECT_EQ(outcome(full, "timeouts") + outcome(full, "unanswered"), full["vlm_calls"].get<std::uint64_t>());
  fs::remove_all(out);
  fs::remove(config);
}

TEST(EvalVlm, NoServerCountsAsUnavailable) {
  const fs::path config = short_timeout_config();
  const fs::path out = scratch_path("eval_vlm_absent");
  // Port 1: nothing listens there, the connection is refused.
  const CommandRun run = eval("--mode teleport --max-calls 2 --config " + config.string() +
                              " --vlm http://127.0.0.1:1 --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::json> lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(outcome(lines[0], "unavailable"), 2u);
  EXPECT_EQ(lines[0]["failed_calls"][1][2], "unavailable");
  fs::remove_all(out);
  fs::remove(config);
}

// The full mode answers a served VLM's call after the time it really took: a STOP that comes a
// second late ends the episode no sooner than a second in (the modelled latency is far shorter).
TEST(EvalVlm, AServedVlmsLatencyInFullModeIsItsRealOne) {
  FakeOpenAiServer server([](std::size_t) { return FakeReply{200, completion("STOP"), 1000}; });
  const fs::path out = scratch_path("eval_vlm_latency");
  const CommandRun run =
      eval("--mode full --vlm-latency 0.01 --time-limit 20 --vlm " + server.url() + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::json> lines = lines_of(out / "episodes.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["stop_reason"], "stop");
  EXPECT_GE(lines[0]["time_s"].get<double>(), 1.0);
  fs::remove_all(out);
}

TEST(EvalVlm, TheApiKeyVariableIsSentAsTheBearer) {
  ::setenv("EVAL_VLM_TEST_KEY", "sk-scripted", 1);
  FakeOpenAiServer server([](std::size_t) { return FakeReply{200, completion("STOP")}; });
  const fs::path out = scratch_path("eval_vlm_key");
  const CommandRun run = eval("--mode teleport --api-key-env EVAL_VLM_TEST_KEY --vlm " + server.url() +
                              " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  ASSERT_EQ(server.requests().size(), 1u);
  EXPECT_EQ(server.requests()[0].authorization, "Bearer sk-scripted");
  fs::remove_all(out);
}

TEST(EvalVlm, BadVlmOptionsAreUsageErrors) {
  const fs::path out = scratch_path("eval_vlm_bad");
  const std::pair<std::string, std::string> cases[] = {
      {"--vlm http://127.0.0.1:1 --format hieroglyphs", "--format"},
      {"--vlm ftp://127.0.0.1:1", "--vlm"},
      {"--vlm http://127.0.0.1:1 --api-key-env EVAL_VLM_TEST_UNSET_VARIABLE", "EVAL_VLM_TEST_UNSET_VARIABLE"},
      {"--vlm-model some-model", "--vlm URL"},
      {"--max-calls 0", "--max-calls"}};
  for (const auto& [arguments, named] : cases) {
    const CommandRun run = eval(arguments + " --out " + out.string());
    EXPECT_EQ(run.code, 2) << arguments << ": " << run.output;
    EXPECT_NE(run.output.find(named), std::string::npos) << arguments << ": " << run.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace robostral::sim
