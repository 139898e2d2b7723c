// Two robots on one DDS domain (64): two robostral-navd processes with api.namespace robot1 and
// /robot2, and robostral-nav --namespace reaching only its own: an e-stop sent to robot1 stops robot1
// and leaves robot2 as it was, an instruction to robot2 reaches robot2 alone, and without --namespace
// (or with a namespace no daemon has) the command finds no daemon and says to check --namespace.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thread>

#include "tests/integration/daemon/navd_process.hpp"
#include "tests/support/fake_openai_server.hpp"

namespace robostral {
namespace {

namespace fs = std::filesystem;
using planner::testing::completion;
using planner::testing::FakeOpenAiServer;
using planner::testing::FakeReply;

constexpr int kDomain = 64;

testing::CommandRun nav(const std::string& args) {
  return testing::run_command(std::string(ROBOSTRAL_NAV) + " " + args + " --loopback --domain " +
                              std::to_string(kDomain));
}

nlohmann::json status_of(const std::string& ns) {
  const testing::CommandRun run = nav("status --namespace " + ns + " --timeout 3");
  const std::size_t brace = run.output.find('{');
  if (run.code != 0 || brace == std::string::npos) return {};
  return nlohmann::json::parse(run.output.substr(brace), nullptr, false);
}

class TwoRobots : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("nav-namespace-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "frames");
    for (int i = 0; i < 2; ++i) {
      cv::imwrite((dir_ / "frames" / ("frame" + std::to_string(i) + ".png")).string(),
                  cv::Mat(480, 640, CV_8UC3, cv::Scalar(60.0 * i, 90, 160)));
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  void start(testing::NavdProcess& navd, const std::string& name, const std::string& ns) {
    const fs::path config = dir_ / (name + ".yaml");
    std::ofstream(config) << "platform: {type: sim, name: " << name << "}\n"
                          << "camera: {source: folder, path: " << (dir_ / "frames").string()
                          << ", loop: true, fps: 10}\n"
                          << "planner: {url: \"" << server_.url() << "\", min_period_s: 0.3, timeout_s: 5}\n"
                          << "dds: {enabled: true, domain_id: " << kDomain
                          << ", interface: lo, multicast: false, peers: [127.0.0.1]}\n"
                          << "api: {namespace: " << ns << "}\n"
                          << "rt: {lock_memory: false}\n";
    ASSERT_TRUE(navd.start(ROBOSTRAL_NAVD, config.string(), (dir_ / (name + ".log")).string()));
  }

  FakeOpenAiServer server_{[](std::size_t) {
    return FakeReply{200, completion(R"({"action":"move","dx":4.0,"dy":0.0,"dtheta":0.0})")};
  }};
  fs::path dir_;
  testing::NavdProcess robot1_, robot2_;
};

TEST_F(TwoRobots, EachCommandReachesOnlyItsOwnDaemon) {
  start(robot1_, "bot-one", "robot1");
  start(robot2_, "bot-two", "/robot2");
  nlohmann::json one;
  nlohmann::json two;
  for (int i = 0; i < 10 && (one.is_null() || two.is_null()); ++i) {
    if (one.is_null()) one = status_of("robot1");
    if (two.is_null()) two = status_of("robot2");
  }
  ASSERT_TRUE(one.is_object()) << robot1_.log();
  ASSERT_TRUE(two.is_object()) << robot2_.log();

  testing::CommandRun run = nav("estop --namespace robot1");
  ASSERT_EQ(run.code, 0) << run.output << robot1_.log();
  run = nav("instruct 'drive down the hall' --namespace /robot2/");
  ASSERT_EQ(run.code, 0) << run.output << robot2_.log();
  EXPECT_NE(run.output.find("instruction accepted: navigating"), std::string::npos) << run.output;

  one = status_of("robot1");
  two = status_of("robot2");
  ASSERT_TRUE(one.is_object() && two.is_object());
  EXPECT_EQ(one["state"], "estop") << one.dump();
  EXPECT_EQ(one["commands"]["estop"], 1) << one.dump();
  EXPECT_EQ(one["commands"]["instruction"], 0) << one.dump();
  EXPECT_EQ(two["state"], "navigating") << two.dump();
  EXPECT_EQ(two["commands"]["estop"], 0) << two.dump();
  EXPECT_EQ(two["instruction"], "drive down the hall") << two.dump();

  // No daemon answers outside the namespaces, and the error says where to look.
  run = nav("estop --timeout 1");
  EXPECT_EQ(run.code, 1) << run.output;
  EXPECT_NE(run.output.find("on /robostral/status"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("Is --namespace its api.namespace (none given)?"), std::string::npos)
      << run.output;
  run = nav("status --namespace robot3 --timeout 1");
  EXPECT_EQ(run.code, 1) << run.output;
  EXPECT_NE(run.output.find("/robot3/robostral/status"), std::string::npos) << run.output;
  EXPECT_EQ(status_of("robot2")["commands"]["estop"], 0);

  run = nav("status --namespace 1robot");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("not a ROS 2 namespace"), std::string::npos) << run.output;

  robot1_.signal(SIGTERM);
  robot2_.signal(SIGTERM);
  EXPECT_EQ(robot1_.wait_exit(std::chrono::seconds(10)), 0) << robot1_.log();
  EXPECT_EQ(robot2_.wait_exit(std::chrono::seconds(10)), 0) << robot2_.log();
}

}  // namespace
}  // namespace robostral
