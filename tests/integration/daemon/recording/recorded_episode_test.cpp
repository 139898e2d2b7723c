// A simulated episode recorded by the io thread's RecordingPart (in simulated time, stepped after
// each io step): Foxglove's own reader reads every topic back with the counts the recorder reports;
// `robostral-nav replay` reproduces the run (exit 0); a recording with one answer changed is
// reported as differing at that answer; and a recorder that cannot write (unwritable directory,
// full disk) counts its errors while the robot drives exactly as it does with a working one.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "daemon/recording/mcap_reader.hpp"
#include "daemon/recording/mcap_writer.hpp"
#include "daemon/recording/replay.hpp"
#include "daemon/recording/ros2_cdr_decoders.hpp"
#include "daemon/recording/ros2_cdr_messages.hpp"
#include "sim/episode_run/episode_runner.hpp"
#include "sim/world/episode_sampler.hpp"
#include "sim/world/scene_loader.hpp"

namespace robostral::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kEpisodeSeconds = 25.0;

std::string temp_dir(const std::string& name) {
  std::string dir = testing::TempDir() + "robostral-" + name + "-" + std::to_string(getpid());
  fs::remove_all(dir);
  return dir;
}

std::string run(const std::string& command, int* exit_code) {
  std::string out;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

Episode test_episode() {
  Result<Scene> scene = load_shipped_scene("apartment");
  EXPECT_TRUE(scene) << scene.status().message();
  EpisodeSamplerOptions sampler;
  sampler.seed = 1;
  sampler.count = 1;
  Result<std::vector<Episode>> episodes = sample_episodes(*scene, "apartment", sampler);
  EXPECT_TRUE(episodes && !episodes->empty());
  return episodes->front();
}

EpisodeResult run_recorded(const std::string& directory, double seconds, double max_file_mb = 1.0) {
  EpisodeRunOptions options;
  options.time_limit_s = seconds;
  options.recording.enabled = !directory.empty();
  options.recording.directory = directory;
  options.recording.max_file_mb = max_file_mb;  // a few files: replay reads across rotation
  options.recording.max_files = 1000;
  Result<EpisodeResult> result = run_episode_full(test_episode(), options);
  EXPECT_TRUE(result) << result.status().message();
  return result ? *result : EpisodeResult{};
}

std::string file_list(const std::vector<std::string>& files) {
  std::string out;
  for (const std::string& f : files) out += " '" + f + "'";
  return out;
}

class RecordedEpisode : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp_dir("recorded-episode"));
    made_at_ = wall_clock_now();
    result_ = new EpisodeResult(run_recorded(*dir_, kEpisodeSeconds));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete result_;
    delete dir_;
  }
  static std::string* dir_;
  static EpisodeResult* result_;
  static std::int64_t made_at_;  // wall-clock time when the recording started
};
std::string* RecordedEpisode::dir_ = nullptr;
EpisodeResult* RecordedEpisode::result_ = nullptr;
std::int64_t RecordedEpisode::made_at_ = 0;

// What ROS and Foxglove show: wall-clock stamps and log times, though the episode ran in simulated time.
TEST_F(RecordedEpisode, ItsFirstStampIsTheWallClockTimeItWasMadeAt) {
  ASSERT_FALSE(result_->recording_files.empty());
  std::optional<std::uint64_t> first_log_time;
  std::optional<Timestamp> first_odom;
  std::uint64_t odom_log_time = 0;
  Result<recording::McapSummary> summary = recording::read_mcap(
      result_->recording_files.front(),
      [&](const recording::McapChannel& channel, const recording::McapMessageView& m) -> Status {
        if (!first_log_time) first_log_time = m.log_time;
        if (channel.topic == "/odom" && !first_odom) {
          Result<recording::DecodedOdometry> odom = recording::decode_odometry(m.data);
          if (!odom) return odom.status();
          first_odom = odom->stamp;
          odom_log_time = m.log_time;
        }
        return Status::ok();
      });
  ASSERT_TRUE(summary) << summary.status().message();
  ASSERT_TRUE(first_log_time && first_odom);
  const auto minute = static_cast<double>(seconds(60.0));
  EXPECT_NEAR(static_cast<double>(*first_log_time), static_cast<double>(made_at_), minute);
  EXPECT_NEAR(static_cast<double>(*first_odom), static_cast<double>(made_at_), minute);
  EXPECT_EQ(static_cast<std::uint64_t>(*first_odom), odom_log_time) << "a message's log time is its stamp";
}

TEST_F(RecordedEpisode, EveryTopicReadsBackInFoxglovesReaderWithTheRecordersCounts) {
  const EpisodeResult& result = *result_;
  ASSERT_GT(result.recording_files.size(), 1U) << "the size bound should have rotated the recording";
  EXPECT_EQ(result.recording_errors, 0U);
  int code = 0;
  const std::string out = run("node " ROBOSTRAL_MCAP_READER + file_list(result.recording_files), &code);
  ASSERT_EQ(code, 0) << out.substr(0, 2000);
  const nlohmann::json read = nlohmann::json::parse(out);
  std::map<std::string, std::uint64_t> counts;
  std::map<std::string, std::string> schemas;
  for (const auto& file : read["files"]) {
    EXPECT_TRUE(file["footer"].get<bool>()) << file["path"];
    for (const auto& [topic, channel] : file["channels"].items()) {
      counts[topic] += channel["count"].get<std::uint64_t>();
      schemas[topic] = channel["schema"];
    }
    for (const auto& message : file["messages"]) {
      if (message["topic"] == "/robostral/vlm") {
        // The request keeps each image as its frame id, not its pixels.
        const std::string text = message["data"]["data"];
        EXPECT_EQ(text.find("base64"), std::string::npos);
        EXPECT_NE(text.find("frame:cam0/"), std::string::npos);
      } else if (message["topic"] == "/tf_static") {
        // Foxglove's 3D panel places the camera from these: base → camera_link → optical frame.
        const auto& transforms = message["data"]["transforms"];
        ASSERT_EQ(transforms.size(), 2U);
        EXPECT_EQ(transforms[0]["header"]["frame_id"], "base_link");
        EXPECT_EQ(transforms[1]["child_frame_id"], "camera_optical_frame");
      } else if (message["topic"] == "/tf") {
        EXPECT_EQ(message["data"]["transforms"][0]["child_frame_id"], "base_link");
      } else if (message["topic"] == "/camera/image/compressed") {
        EXPECT_EQ(message["data"]["header"]["frame_id"], "camera_optical_frame");
      }
    }
  }
  for (const auto& [topic, written] : result.recorded_counts) {
    EXPECT_GT(written, 0U) << topic;
    EXPECT_EQ(counts[topic], written) << topic;
  }
  EXPECT_EQ(schemas["/odom"], "nav_msgs/msg/Odometry");
  EXPECT_EQ(schemas["/camera/image/compressed"], "sensor_msgs/msg/CompressedImage");
  EXPECT_EQ(schemas["/cmd_vel"], "geometry_msgs/msg/TwistStamped");
  EXPECT_EQ(schemas["/diagnostics"], "diagnostic_msgs/msg/DiagnosticArray");
  EXPECT_EQ(schemas["/robostral/plan"], "nav_msgs/msg/Path");
  EXPECT_EQ(schemas["/robostral/waypoint"], "geometry_msgs/msg/PoseStamped");
  EXPECT_EQ(schemas["/tf"], "tf2_msgs/msg/TFMessage");
  EXPECT_EQ(schemas["/tf_static"], "tf2_msgs/msg/TFMessage");
  // Latched: at the start of every file.
  EXPECT_EQ(counts["/tf_static"], result.recording_files.size());
  EXPECT_EQ(counts["/tf"], counts["/odom"]);
  // 100 Hz odometry over the whole run.
  EXPECT_GE(counts["/odom"], static_cast<std::uint64_t>(kEpisodeSeconds * 100.0 * 0.9));
}

TEST_F(RecordedEpisode, OurReaderChecksTheCrcAndReadsTheSameMessages) {
  std::uint64_t messages = 0;
  for (const std::string& file : result_->recording_files) {
    Result<recording::McapSummary> summary = recording::read_mcap(file, {});
    ASSERT_TRUE(summary) << summary.status().message();
    EXPECT_TRUE(summary->complete);
    EXPECT_TRUE(summary->crc_checked);
    messages += summary->messages;
  }
  std::uint64_t written = 0;
  for (const auto& [topic, n] : result_->recorded_counts) written += n;
  EXPECT_EQ(messages, written);
}

TEST_F(RecordedEpisode, ReplayReproducesTheRecordedRun) {
  Result<recording::ReplayReport> report = recording::replay_recording(result_->recording_files);
  ASSERT_TRUE(report) << report.status().message();
  for (const recording::StreamComparison& s : report->streams) {
    EXPECT_GT(s.compared, 0U) << s.stream;
    EXPECT_EQ(s.differing, 0U) << s.stream << ": " << s.first_detail;
  }
  ASSERT_EQ(report->streams.size(), 3U);
  int code = 0;
  const std::string out =
      run(std::string(ROBOSTRAL_NAV) + " replay" + file_list(result_->recording_files), &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("replay reproduces the recording"), std::string::npos) << out;
}

// Rewrites `file` into `out` with its n-th accepted answer changed (dx moved by 0.4 m, a pointed
// target by 5 % of the image width); returns that answer's time, 0 when the file has no such answer.
Timestamp tamper(const std::string& file, const std::string& out, int n) {
  std::vector<recording::McapChannel> channels;
  struct Message {
    std::uint16_t channel;
    std::uint64_t log_time;
    std::vector<std::uint8_t> data;
  };
  std::vector<Message> messages;
  int seen = 0;
  Timestamp changed = 0;
  Result<recording::McapSummary> summary = recording::read_mcap(
      file, [&](const recording::McapChannel& channel, const recording::McapMessageView& m) {
        std::vector<std::uint8_t> data(m.data.begin(), m.data.end());
        if (channel.topic == "/robostral/vlm") {
          nlohmann::json exchange = nlohmann::json::parse(*recording::decode_string(m.data));
          if (exchange["outcome"] == "waypoint" && seen++ == n) {
            nlohmann::json reply = nlohmann::json::parse(exchange["reply"].get<std::string>());
            nlohmann::json answer =
                nlohmann::json::parse(reply["choices"][0]["message"]["content"].get<std::string>());
            answer["dx"] = answer["dx"].get<double>() + 0.4;
            if (answer["action"] == "point") {
              // A pointed target moves with (u, v), not with its co-predicted dx: move it too.
              const double u = answer["u"].get<double>();
              answer["u"] = u > 0.5 ? u - 0.05 : u + 0.05;
            }
            reply["choices"][0]["message"]["content"] = answer.dump();
            exchange["reply"] = reply.dump();
            data = recording::encode_string(exchange.dump());
            changed = exchange["answered_time"].get<Timestamp>();
          }
        }
        messages.push_back({m.channel, m.log_time, std::move(data)});
        return Status::ok();
      });
  EXPECT_TRUE(summary) << summary.status().message();
  Result<recording::McapWriter> writer = recording::McapWriter::open(out);
  EXPECT_TRUE(writer);
  for (const auto& [id, channel] : summary->channels) {
    // Channel ids are given in order from 1, as the recorder registered them.
    EXPECT_EQ(*writer->add_channel(channel.topic, {channel.schema_name, channel.schema_data}), id);
  }
  for (const Message& m : messages) EXPECT_TRUE(writer->write(m.channel, m.log_time, m.data));
  EXPECT_TRUE(writer->close());
  return seen > n ? changed : 0;
}

TEST_F(RecordedEpisode, AChangedAnswerIsReportedAtItsTime) {
  const std::string dir = temp_dir("tampered");
  fs::create_directories(dir);
  std::vector<std::string> files;
  Timestamp changed = 0;
  for (const std::string& file : result_->recording_files) {
    const std::string copy = dir + "/" + fs::path(file).filename().string();
    if (changed == 0) {
      // The second accepted answer of the first file that has two.
      changed = tamper(file, copy, 1);
    } else {
      fs::copy_file(file, copy);
    }
    files.push_back(copy);
  }
  ASSERT_NE(changed, 0) << "the run should have at least two accepted answers";
  Result<recording::ReplayReport> report = recording::replay_recording(files);
  ASSERT_TRUE(report) << report.status().message();
  const recording::StreamComparison& waypoints = report->streams.at(0);
  EXPECT_EQ(waypoints.stream, "waypoints");
  EXPECT_EQ(waypoints.differing, 1U);
  ASSERT_TRUE(waypoints.first_time);
  EXPECT_EQ(*waypoints.first_time, changed);
  EXPECT_GE(waypoints.max_difference, 0.4 - 1e-9);
  EXPECT_NE(waypoints.first_detail.find("dx"), std::string::npos) << waypoints.first_detail;
  // The plans and the commands follow the changed waypoint from then on, and not before.
  const recording::StreamComparison& chunks = report->streams.at(1);
  const recording::StreamComparison& commands = report->streams.at(2);
  ASSERT_TRUE(chunks.first_time) << "the changed answer should change the plans";
  // A chunk is stamped with its t0, the base state the policy read: one control tick before the
  // policy tick that first had the answer.
  EXPECT_GE(*chunks.first_time, changed - millis(10));
  ASSERT_TRUE(commands.first_time) << "the changed plans should change the commands";
  EXPECT_GT(*commands.first_time, *chunks.first_time);
  int code = 0;
  const std::string out = run(std::string(ROBOSTRAL_NAV) + " replay" + file_list(files), &code);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("DIFFERS"), std::string::npos) << out;
  fs::remove_all(dir);
}

// Both failures below leave the robot's run exactly as it is with a working recorder (the run is
// deterministic in simulated time), the errors counted.
void expect_same_drive(const EpisodeResult& broken, const EpisodeResult& reference) {
  ASSERT_GT(broken.trajectory.size(), 10U);
  ASSERT_GE(reference.trajectory.size(), broken.trajectory.size());
  // The shorter run's trajectory is the reference's up to its last point (taken at its time limit).
  for (std::size_t i = 0; i + 1 < broken.trajectory.size(); ++i) {
    EXPECT_NEAR((broken.trajectory[i] - reference.trajectory[i]).norm(), 0.0, 1e-9) << "point " << i;
  }
}

TEST_F(RecordedEpisode, AnUnwritableDirectoryIsCountedAndTheRobotDrivesOn) {
  const std::string base = temp_dir("unwritable");
  fs::create_directories(base);
  std::ofstream(base + "/not-a-directory") << "x";
  const EpisodeResult broken = run_recorded(base + "/not-a-directory/recordings", 8.0);
  EXPECT_GT(broken.recording_errors, 0U);
  EXPECT_TRUE(broken.recording_files.empty());
  expect_same_drive(broken, *result_);
  fs::remove_all(base);
}

TEST_F(RecordedEpisode, AFullDiskIsCountedAndTheRobotDrivesOn) {
  const std::string dir = temp_dir("full-disk");
  fs::create_directories(dir);
  // Every file the recorder may open is the full device.
  for (int i = 0; i < 64; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "/episode-%04d.mcap", i);
    fs::create_symlink("/dev/full", dir + name);
  }
  const EpisodeResult broken = run_recorded(dir, 8.0);
  EXPECT_GT(broken.recording_errors, 0U);
  expect_same_drive(broken, *result_);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace robostral::sim
