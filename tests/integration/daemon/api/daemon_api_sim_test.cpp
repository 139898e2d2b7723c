// The daemon's DDS API against a whole Runtime on the simulated robot in simulated time (the API runs
// in SimScheduler's after-io hook, as DaemonIo runs it after io_step), with a test peer on the same
// loopback participant: commands in, /odom, /tf, /tf_static, /robostral/plan, /robostral/waypoint,
// /robostral/status and /diagnostics out, under a namespace too. Domains 164..169, 177, 178 and 61..62, 65.
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "daemon/api/api_topics.hpp"
#include "daemon/api/daemon_api.hpp"
#include "daemon/api/ros_api_messages.hpp"
#include "daemon/recording/ros2_cdr_messages.hpp"
#include "daemon/runtime/make_runtime_policy.hpp"
#include "daemon/runtime/runtime.hpp"
#include "daemon/runtime/sim_scheduler.hpp"
#include "drivers/dds/ros_conversions.hpp"
#include "sim/robot/sim_robot.hpp"
#include "tests/integration/drivers/dds_test_support.hpp"

namespace robostral {
namespace {

using nlohmann::json;

// A VLM stand-in: the displacement from the robot's pose at the newest frame to a goal 3 m ahead
// (so the episode lasts), STOP within 0.15 m.
class GoalOracle final : public planner::ChatTransport {
 public:
  Result<std::string> complete(const std::string&, const std::atomic<bool>&) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Pose2 rel = Pose2::between(pose_, goal_);
    json answer = std::hypot(rel.x, rel.y) < 0.15
                      ? json{{"action", "stop"}}
                      : json{{"action", "move"}, {"dx", rel.x}, {"dy", rel.y}, {"dtheta", rel.theta}};
    const json reply = {{"choices", {{{"message", {{"role", "assistant"}, {"content", answer.dump()}}}}}}};
    return reply.dump();
  }
  void set_pose(const Pose2& pose) {
    const std::lock_guard<std::mutex> lock(mutex_);
    pose_ = pose;
  }

 private:
  std::mutex mutex_;
  Pose2 pose_;
  Pose2 goal_{3.0, 0.0, 0.0};
};

// Everything the test peer receives, newest last.
template <typename T, typename Keep>
void take_all(dds::Reader<T>& reader, Keep keep) {
  reader.take([&](const T& sample, const dds_sample_info_t&) { keep(sample); });
}

class DaemonApiInSimulation : public ::testing::Test {
 protected:
  void start(int domain) {
    participant_ = dds::testing::loopback_participant(domain);
    ASSERT_NE(participant_, nullptr);
    config_.platform.type = "sim";
    config_.platform.name = "test-bot";
    config_.planner.min_period_s = 0.5;
    auto robot = std::make_unique<sim::SimRobot>(SimPlatformConfig{});
    robot_ = robot.get();
    auto oracle = std::make_unique<GoalOracle>();
    oracle_ = oracle.get();
    RuntimeParts parts;
    Result<std::unique_ptr<Policy>> policy = make_runtime_policy(config_, robot_->capabilities(), clock_);
    ASSERT_TRUE(policy) << policy.status().message();
    parts.policy = std::move(policy).value();
    parts.platform = std::move(robot);
    parts.transport = std::move(oracle);
    runtime_ = std::make_unique<Runtime>(config_, std::move(parts), clock_);
    auto api = DaemonApi::create(config_.api, *runtime_, *participant_, {}, "test-bot");
    ASSERT_TRUE(api) << api.status().message();
    api_ = std::move(api).value();
    scheduler_ = std::make_unique<SimScheduler>(*runtime_, clock_);
    scheduler_->set_before_control([this](Timestamp now) {
      if (now - last_frame_ < millis(100)) return;
      last_frame_ = now;
      Frame frame;
      frame.id = ++frame_id_;
      frame.capture_time = now;
      frame.image = cv::Mat(config_.camera.height, config_.camera.width, CV_8UC3,
                            cv::Scalar(static_cast<double>(frame_id_ % 255), 80, 40));
      runtime_->frames().push(std::move(frame));
      oracle_->set_pose(robot_->true_pose());
    });
    scheduler_->set_after_io([this](Timestamp now) {
      api_->step(now);
      collect();
    });
    using dds::QosProfile;
    dds::Participant& p = *participant_;
    const auto ns = [this](const char* topic) { return api::namespaced(config_.api.ros_namespace, topic); };
    instruction_ = dds::Writer<dds::msg::String>::create(p, ns(api::kInstructionTopic)).value();
    cancel_ = dds::Writer<dds::msg::Empty>::create(p, ns(api::kCancelTopic)).value();
    estop_ = dds::Writer<dds::msg::Bool>::create(p, ns(api::kEstopTopic)).value();
    stale_estop_ = dds::Writer<dds::msg::Bool>::create(p, ns(api::kEstopTopic)).value();
    release_ = dds::Writer<dds::msg::Empty>::create(p, ns(api::kEstopReleaseTopic)).value();
    teleop_ = dds::Writer<dds::msg::Twist>::create(p, ns(api::kTeleopTopic), QosProfile::kSensorData).value();
    odom_ = dds::Reader<dds::msg::Odometry>::create(p, ns(api::kOdomTopic), QosProfile::kRosDefault).value();
    plan_ = dds::Reader<dds::msg::Path>::create(p, ns(api::kPlanTopic), QosProfile::kRosDefault).value();
    waypoint_ =
        dds::Reader<dds::msg::PoseStamped>::create(p, ns(api::kWaypointTopic), QosProfile::kRosDefault)
            .value();
    status_ =
        dds::Reader<dds::msg::String>::create(p, ns(api::kStatusTopic), QosProfile::kRosDefault).value();
    diagnostics_ =
        dds::Reader<dds::msg::DiagnosticArray>::create(p, ns(api::kDiagnosticsTopic), QosProfile::kRosDefault)
            .value();
    tf_ = dds::Reader<dds::msg::TFMessage>::create(p, ns(api::kTfTopic), QosProfile::kRosDefault).value();
    ASSERT_TRUE(runtime_->start(clock_.now()));
  }

  void collect() {
    take_all(odom_, [&](const dds::msg::Odometry& m) {
      ++odom_count_;
      odom_last_ = dds::from_ros_pose(m.pose.pose);
      odom_by_stamp_[dds::from_ros_time(m.header.stamp)] = odom_last_;
      EXPECT_STREQ(m.header.frame_id, "odom");
      EXPECT_STREQ(m.child_frame_id, "base_link");
    });
    take_all(plan_, [&](const dds::msg::Path& m) {
      ++plan_count_;
      plan_poses_ = m.poses._length;
      if (m.poses._length > 0) plan_end_ = dds::from_ros_pose(m.poses._buffer[m.poses._length - 1].pose);
    });
    take_all(waypoint_, [&](const dds::msg::PoseStamped& m) {
      ++waypoint_count_;
      waypoint_last_ = dds::from_ros_pose(m.pose);
    });
    take_all(status_, [&](const dds::msg::String& m) {
      ++status_count_;
      status_last_ = json::parse(m.data);
    });
    take_all(diagnostics_, [&](const dds::msg::DiagnosticArray& m) {
      ++diagnostics_count_;
      diagnostics_last_ = api::from_message(m);
    });
    take_all(tf_, [&](const dds::msg::TFMessage& m) {
      ++tf_count_;
      ASSERT_EQ(m.transforms._length, 1U);
      const dds::msg::TransformStamped& t = m.transforms._buffer[0];
      EXPECT_STREQ(t.header.frame_id, "odom");
      EXPECT_STREQ(t.child_frame_id, "base_link");
      const auto& q = t.transform.rotation;
      tf_by_stamp_[dds::from_ros_time(t.header.stamp)] = {
          t.transform.translation.x, t.transform.translation.y, dds::yaw_of(q.w, q.x, q.y, q.z)};
    });
  }

  void run(Duration d) { scheduler_->run_until(clock_.now() + d); }
  void instruct(const std::string& text) {
    dds::msg::String m{};
    m.data = const_cast<char*>(text.c_str());
    ASSERT_TRUE(instruction_.write(m));
  }
  void send_estop(bool engage) {
    dds::msg::Bool m{};
    m.data = engage;
    ASSERT_TRUE(estop_.write(m));
  }
  void send_release() { ASSERT_TRUE(release_.write(dds::msg::Empty{})); }
  void send_teleop(const Twist2& twist) { ASSERT_TRUE(teleop_.write(dds::to_ros_twist(twist))); }
  // Teleop at 20 Hz for `d` of simulated time.
  void drive(const Twist2& twist, Duration d) {
    const Timestamp until = clock_.now() + d;
    while (clock_.now() < until) {
      send_teleop(twist);
      run(millis(50));
    }
  }
  // The policy keeps planning rest chunks at the robot's pose, so "at rest" is near zero, not zero.
  void expect_at_rest() const {
    const Twist2 command = runtime_->control().last_command();
    EXPECT_NEAR(command.vx, 0.0, 1e-3);
    EXPECT_NEAR(command.vy, 0.0, 1e-3);
    EXPECT_NEAR(command.wz, 0.0, 1e-3);
  }
  std::string value_of(const std::string& status, const std::string& key) const {
    for (const auto& s : diagnostics_last_.status) {
      if (s.name != status) continue;
      for (const auto& kv : s.values) {
        if (kv.key == key) return kv.value;
      }
    }
    return "";
  }

  DaemonConfig config_;
  ManualClock clock_{seconds(1.0)};
  std::unique_ptr<dds::Participant> participant_;
  sim::SimRobot* robot_ = nullptr;
  GoalOracle* oracle_ = nullptr;
  std::unique_ptr<Runtime> runtime_;
  std::unique_ptr<DaemonApi> api_;
  std::unique_ptr<SimScheduler> scheduler_;
  Timestamp last_frame_ = 0;
  std::uint64_t frame_id_ = 0;

  dds::Writer<dds::msg::String> instruction_;
  dds::Writer<dds::msg::Empty> cancel_;
  dds::Writer<dds::msg::Bool> estop_;
  dds::Writer<dds::msg::Bool> stale_estop_;  // a second publisher on /robostral/estop
  dds::Writer<dds::msg::Empty> release_;
  dds::Writer<dds::msg::Twist> teleop_;
  dds::Reader<dds::msg::Odometry> odom_;
  dds::Reader<dds::msg::Path> plan_;
  dds::Reader<dds::msg::PoseStamped> waypoint_;
  dds::Reader<dds::msg::String> status_;
  dds::Reader<dds::msg::DiagnosticArray> diagnostics_;
  dds::Reader<dds::msg::TFMessage> tf_;

  int tf_count_ = 0;
  std::map<std::int64_t, Pose2> odom_by_stamp_, tf_by_stamp_;  // by header stamp, wall-clock ns
  int odom_count_ = 0, plan_count_ = 0, waypoint_count_ = 0, status_count_ = 0, diagnostics_count_ = 0;
  Pose2 odom_last_, plan_end_, waypoint_last_;
  std::uint32_t plan_poses_ = 0;
  json status_last_;
  api::DiagnosticsReport diagnostics_last_;
};

TEST_F(DaemonApiInSimulation, AnInstructionStartsAnEpisodeAndCancelStopsIt) {
  start(164);
  run(millis(500));
  ASSERT_GT(status_count_, 0);
  EXPECT_EQ(status_last_["state"], "active");
  instruct("drive to the end of the corridor");
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kNavigating);
  EXPECT_EQ(status_last_["state"], "navigating");
  EXPECT_EQ(status_last_["instruction"], "drive to the end of the corridor");
  EXPECT_EQ(status_last_["last_instruction"]["accepted"], true);
  run(seconds(4.0));
  EXPECT_GT(robot_->true_pose().x, 0.3);

  // Outputs: odometry at the io rate, the plan in the odom frame ahead of the robot, the waypoint.
  EXPECT_GT(odom_count_, 150);
  EXPECT_NEAR(odom_last_.x, runtime_->snapshot().pose.x, 0.1);
  EXPECT_GT(plan_count_, 10);
  EXPECT_EQ(plan_poses_, 30U);
  EXPECT_GT(plan_end_.x, runtime_->snapshot().pose.x - 0.05);
  EXPECT_GT(waypoint_count_, 0);
  EXPECT_NEAR(waypoint_last_.x, 3.0, 0.5) << "the waypoint is the goal in the odom frame";
  EXPECT_TRUE(status_last_["waypoint"].is_object());
  EXPECT_NEAR(status_last_["pose"]["x"].get<double>(), runtime_->snapshot().pose.x, 0.1);

  ASSERT_TRUE(cancel_.write(dds::msg::Empty{}));
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kIdle);
  EXPECT_EQ(status_last_["state"], "idle");
  EXPECT_EQ(status_last_["commands"]["cancel"], 1);
  run(seconds(3.0));
  EXPECT_NEAR(robot_->true_twist().vx, 0.0, 1e-3);
}

TEST_F(DaemonApiInSimulation, EstopZeroesTheCommandRefusesInstructionsAndReleases) {
  start(165);
  instruct("drive to the end of the corridor");
  run(seconds(3.0));
  ASSERT_GT(std::abs(robot_->true_twist().vx), 0.05);
  send_estop(true);
  run(millis(100));
  EXPECT_EQ(runtime_->control().last_command(), Twist2{});
  EXPECT_EQ(runtime_->state(), LifecycleState::kEstop);
  EXPECT_EQ(status_last_["state"], "estop");
  instruct("go anyway");
  run(millis(100));
  EXPECT_EQ(status_last_["last_instruction"]["accepted"], false);
  EXPECT_NE(status_last_["last_instruction"]["reason"].get<std::string>().find("estop"), std::string::npos)
      << status_last_.dump();
  EXPECT_EQ(status_last_["rejects"]["refused"], 1);
  // Teleop never clears an e-stop.
  drive({0.3, 0.0, 0.0}, seconds(1.0));
  EXPECT_EQ(runtime_->control().last_command(), Twist2{});
  EXPECT_EQ(runtime_->state(), LifecycleState::kEstop);
  send_release();
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kIdle);
  EXPECT_EQ(status_last_["state"], "idle");
  EXPECT_EQ(status_last_["commands"]["release"], 1);
}

TEST_F(DaemonApiInSimulation, FalseOnTheEstopTopicFromAnotherPublisherNeverReleases) {
  start(169);
  instruct("drive to the end of the corridor");
  run(seconds(3.0));
  ASSERT_GT(std::abs(robot_->true_twist().vx), 0.05);
  send_estop(true);
  // Another node keeps publishing false at 10 Hz (an old tool, a dashboard's idle state).
  for (int i = 0; i < 30; ++i) {
    dds::msg::Bool stale{};
    stale.data = false;
    ASSERT_TRUE(stale_estop_.write(stale));
    run(millis(100));
    ASSERT_EQ(runtime_->state(), LifecycleState::kEstop) << "after " << i + 1 << " false";
    ASSERT_EQ(runtime_->control().last_command(), Twist2{});
  }
  run(millis(500));
  EXPECT_NEAR(robot_->true_twist().vx, 0.0, 1e-3);
  EXPECT_EQ(status_last_["state"], "estop");
  EXPECT_EQ(status_last_["commands"]["estop"], 1);
  EXPECT_EQ(status_last_["commands"]["estop_false_ignored"], 30);
  EXPECT_EQ(status_last_["commands"]["release"], 0);
  // The release topic is what releases it.
  send_release();
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kIdle);
}

TEST_F(DaemonApiInSimulation, AFaultWithAnEstopLatchedDuringItNeedsTwoReleases) {
  start(177);
  instruct("drive to the end of the corridor");
  run(seconds(3.0));
  ASSERT_GT(std::abs(robot_->true_twist().vx), 0.05);
  robot_->set_write_failing(true);
  run(millis(100));
  ASSERT_EQ(runtime_->state(), LifecycleState::kFault);
  send_estop(true);  // engaged while in fault
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kFault);
  robot_->set_write_failing(false);
  run(seconds(1.0));  // the platform reconnects (controller.fault_retry_initial_s)

  send_release();  // the first release clears the fault only
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kEstop) << runtime_->state_reason();
  EXPECT_NE(runtime_->state_reason().find("release again"), std::string::npos) << runtime_->state_reason();
  EXPECT_EQ(status_last_["state"], "estop");
  drive({0.3, 0.0, 0.0}, seconds(1.0));  // teleop does not clear it either
  EXPECT_EQ(runtime_->control().last_command(), Twist2{});
  EXPECT_EQ(runtime_->state(), LifecycleState::kEstop);
  run(seconds(1.0));  // teleop released by silence

  send_release();  // the second release clears the e-stop
  run(millis(100));
  EXPECT_EQ(runtime_->state(), LifecycleState::kIdle) << runtime_->state_reason();
  EXPECT_EQ(status_last_["commands"]["release"], 2);
}

TEST_F(DaemonApiInSimulation, StartLatchedHoldsAStreamingTeleopUntilARelease) {
  config_.safety.start_latched = true;
  start(178);
  // A joystick was streaming when the daemon (re)started: nothing moves.
  drive({0.3, 0.0, 0.0}, seconds(2.0));
  EXPECT_EQ(runtime_->state(), LifecycleState::kEstop);
  EXPECT_NE(runtime_->state_reason().find("start_latched"), std::string::npos) << runtime_->state_reason();
  EXPECT_EQ(runtime_->control().last_command(), Twist2{});
  EXPECT_NEAR(robot_->true_pose().x, 0.0, 1e-6);
  EXPECT_EQ(status_last_["state"], "estop");
  EXPECT_GE(status_last_["commands"]["teleop"].get<int>(), 30);
  // After the release the same stream drives.
  send_release();
  drive({0.3, 0.0, 0.0}, seconds(1.5));
  EXPECT_EQ(status_last_["control_mode"], "teleop");
  EXPECT_GT(robot_->true_pose().x, 0.15);
}

TEST_F(DaemonApiInSimulation, TeleopDrivesThroughTheLimitsAndIsReleasedAfterSilence) {
  start(166);
  run(millis(200));
  drive({0.3, 0.0, 0.2}, seconds(1.5));
  EXPECT_EQ(status_last_["control_mode"], "teleop");
  EXPECT_EQ(status_last_["teleop"], true);
  EXPECT_NEAR(runtime_->control().last_command().vx, 0.3, 1e-9);
  EXPECT_GT(robot_->true_pose().x, 0.15);
  // Silence: held for less than 0.5 s, then braked to rest.
  run(millis(300));
  EXPECT_NEAR(runtime_->control().last_command().vx, 0.3, 1e-9);
  run(seconds(1.5));
  expect_at_rest();
  // Released: the controller follows the policy's (rest) chunks again.
  EXPECT_NE(status_last_["control_mode"], "teleop");
  EXPECT_EQ(status_last_["teleop"], false);
  // Too fast: the controller's velocity limit applies.
  drive({5.0, 0.0, 0.0}, seconds(2.0));
  EXPECT_NEAR(runtime_->control().last_command().vx, config_.controller.vx.max_velocity, 1e-9);
}

TEST_F(DaemonApiInSimulation, OversizeGarbageAndOverRateCommandsAreRejectedAndCounted) {
  start(167);
  run(millis(100));
  instruct(std::string(1001, 'a'));
  run(millis(100));
  EXPECT_EQ(status_last_["last_instruction"]["accepted"], false);
  EXPECT_NE(status_last_["last_instruction"]["reason"].get<std::string>().find("too_long"),
            std::string::npos);
  instruct("go \xff\xfe to the door");
  run(millis(100));
  EXPECT_EQ(status_last_["last_instruction"]["reason"], "invalid_utf8");
  EXPECT_NE(runtime_->state(), LifecycleState::kNavigating);
  // A flood of cancels: the burst passes, the rest is rate limited.
  // (10: the reader keeps the last 10 samples between two io steps, as ROS 2's default QoS does.)
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(cancel_.write(dds::msg::Empty{}));
  send_teleop({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  run(millis(100));
  expect_at_rest();
  EXPECT_EQ(status_last_["rejects"]["too_long"], 1);
  EXPECT_EQ(status_last_["rejects"]["invalid_utf8"], 1);
  EXPECT_EQ(status_last_["rejects"]["non_finite"], 1);
  EXPECT_EQ(status_last_["rejects"]["rate_limited"], 5);
  EXPECT_EQ(api_->rejects().of(api::RejectReason::kRateLimited),
            status_last_["rejects"]["rate_limited"].get<std::uint64_t>());
  // An e-stop is never rate limited.
  for (int i = 0; i < 10; ++i) send_estop(true);
  run(millis(100));
  EXPECT_EQ(status_last_["commands"]["estop"], 10);
  EXPECT_EQ(status_last_["rejects"]["rate_limited"], 5);
  EXPECT_EQ(runtime_->state(), LifecycleState::kEstop);
}

TEST_F(DaemonApiInSimulation, StatusAndDiagnosticsArePublishedWithPlausibleFigures) {
  start(168);
  instruct("drive to the end of the corridor");
  run(seconds(5.0));
  // Status at 2 Hz plus changes; diagnostics at 1 Hz (the first second only opens the window).
  EXPECT_GE(status_count_, 10);
  EXPECT_GE(diagnostics_count_, 3);
  EXPECT_LE(diagnostics_count_, 5);
  ASSERT_EQ(diagnostics_last_.status.size(), 4U);
  EXPECT_EQ(diagnostics_last_.status[0].hardware_id, "test-bot");
  EXPECT_NEAR(std::stod(value_of("robostral/threads", "control_hz")), 100.0, 5.0);
  EXPECT_NEAR(std::stod(value_of("robostral/threads", "policy_hz")), 10.0, 1.5);
  EXPECT_NEAR(std::stod(value_of("robostral/threads", "io_hz")), 50.0, 3.0);
  EXPECT_NEAR(std::stod(value_of("robostral/threads", "camera_fps")), 10.0, 1.5);
  EXPECT_FALSE(value_of("robostral/threads", "planner_calls_hz").empty());
  EXPECT_GT(runtime_->planner().counters().calls, 1U);
  EXPECT_GT(std::stoull(value_of("robostral/control_latency", "ticks")), 400U);
  EXPECT_EQ(value_of("robostral/drops", "telemetry_ring"), "0");
  EXPECT_EQ(value_of("robostral/faults", "control_faults"), "0");
  EXPECT_EQ(value_of("robostral/threads", "state"), "navigating");
}

// The serialised bytes (encapsulation header included) of the newest sample on a raw reader.
std::vector<std::uint8_t> newest_wire_bytes(dds_entity_t reader) {
  std::vector<std::uint8_t> bytes;
  ddsi_serdata* data = nullptr;
  dds_sample_info_t info;
  while (dds_takecdr(reader, &data, 1, &info, DDS_ANY_STATE) == 1) {
    bytes.resize(ddsi_serdata_size(data));
    ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
    ddsi_serdata_unref(data);
  }
  return bytes;
}

dds_entity_t raw_reader(dds::Participant& participant, const char* dds_topic, dds::QosProfile profile) {
  const dds::QosPtr qos = dds::make_qos(profile);
  const dds_entity_t topic = dds_create_topic(
      participant.handle(), dds::DdsType<dds::msg::TFMessage>::descriptor(), dds_topic, nullptr, nullptr);
  return dds_create_reader(participant.handle(), topic, qos.get(), nullptr);
}

std::vector<FrameTransform> transforms_of(const dds::msg::TFMessage& m) {
  std::vector<FrameTransform> out;
  for (std::uint32_t i = 0; i < m.transforms._length; ++i) {
    const dds::msg::TransformStamped& t = m.transforms._buffer[i];
    const auto& r = t.transform.rotation;
    out.push_back({t.header.frame_id,
                   t.child_frame_id,
                   {t.transform.translation.x, t.transform.translation.y, t.transform.translation.z},
                   Eigen::Quaterniond(r.w, r.x, r.y, r.z)});
  }
  return out;
}

recording::RosTime ros_time_of(const dds::msg::TFMessage& m) {
  return {m.transforms._buffer[0].header.stamp.sec, m.transforms._buffer[0].header.stamp.nanosec};
}

// /tf: odom → base_link with every /odom, the same pose under the same stamp, the control tick's
// on the wall clock; the bytes are the recorder's for the same transforms.
TEST_F(DaemonApiInSimulation, TfCarriesTheOdometryStampedAsOdomIs) {
  const std::int64_t started = wall_clock_now();
  start(61);
  const dds_entity_t wire = raw_reader(*participant_, "rt/tf", dds::QosProfile::kRosDefault);
  ASSERT_GT(wire, 0);
  drive({0.3, 0.0, 0.3}, seconds(2.0));
  EXPECT_GT(tf_count_, 50);
  EXPECT_EQ(tf_count_, odom_count_);
  for (const auto& [stamp, pose] : tf_by_stamp_) {
    ASSERT_TRUE(odom_by_stamp_.contains(stamp)) << stamp;
    const Pose2& odom = odom_by_stamp_.at(stamp);
    EXPECT_NEAR(pose.x, odom.x, 1e-12);
    EXPECT_NEAR(pose.y, odom.y, 1e-12);
    EXPECT_NEAR(pose.theta, odom.theta, 1e-12);
  }
  ASSERT_FALSE(tf_by_stamp_.empty());
  EXPECT_GT(tf_by_stamp_.rbegin()->second.x, 0.1) << "it drove";
  EXPECT_NEAR(static_cast<double>(tf_by_stamp_.begin()->first), static_cast<double>(started),
              static_cast<double>(seconds(60.0)))
      << "wall-clock stamps";

  // One more io step, then the newest sample typed and as bytes: the same message.
  std::optional<std::vector<std::uint8_t>> recorded;
  scheduler_->set_after_io([&](Timestamp now) {
    api_->step(now);
    take_all(tf_, [&](const dds::msg::TFMessage& m) {
      recorded = recording::encode_tf_message(ros_time_of(m), transforms_of(m));
    });
  });
  (void)newest_wire_bytes(wire);
  run(millis(20));
  ASSERT_TRUE(recorded);
  EXPECT_EQ(newest_wire_bytes(wire), *recorded) << "the recorder writes what the API sends";
}

// /tf_static: the camera's mount, to a reader that joins later (transient-local, as tf2_ros's static
// broadcaster); no /tf where the platform's driver would publish odom → base_link itself.
TEST_F(DaemonApiInSimulation, TfStaticReachesALateJoinerAndTfCanBeSwitchedOff) {
  config_.camera.geometry.mount = {0.5, 0.2, 0.0, 0.0, 0.1, 0.0};  // 0.5 m up, pitched down, 0.1 m ahead
  config_.api.publish_tf = false;
  start(62);
  run(seconds(1.0));
  EXPECT_GT(odom_count_, 10);
  EXPECT_EQ(tf_count_, 0) << "api.publish_tf: false";

  auto late =
      dds::Reader<dds::msg::TFMessage>::create(*participant_, api::kTfStaticTopic, dds::QosProfile::kLatched);
  ASSERT_TRUE(late) << late.status().message();
  const dds_entity_t wire = raw_reader(*participant_, "rt/tf_static", dds::QosProfile::kLatched);
  std::vector<FrameTransform> got;
  std::optional<std::vector<std::uint8_t>> recorded;
  ASSERT_TRUE(dds::testing::eventually([&] {
    late->take([&](const dds::msg::TFMessage& m, const dds_sample_info_t&) {
      got = transforms_of(m);
      recorded = recording::encode_tf_message(ros_time_of(m), got);
    });
    return !got.empty();
  }));
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].parent, "base_link");
  EXPECT_EQ(got[0].child, "camera_link");
  EXPECT_TRUE(got[0].translation.isApprox(Eigen::Vector3d(0.1, 0.0, 0.5), 1e-12));
  // Pitched down 0.2 rad: camera_link's x axis points forward and down.
  const Eigen::Vector3d axis = got[0].rotation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(axis.z(), -std::sin(0.2), 1e-12);
  EXPECT_EQ(got[1].parent, "camera_link");
  EXPECT_EQ(got[1].child, "camera_optical_frame");
  ASSERT_TRUE(recorded);
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(dds::testing::eventually([&] {
    bytes = newest_wire_bytes(wire);
    return !bytes.empty();
  }));
  EXPECT_EQ(bytes, *recorded) << "the recorder writes what the API sends";
}

// api.namespace: the whole API under /robot1 (tf included, as ROS 2 names a namespaced node's tf),
// nothing on the plain names, where another robot's daemon may be.
TEST_F(DaemonApiInSimulation, ANamespacePutsEveryTopicUnderIt) {
  config_.api.ros_namespace = "/robot1";
  start(65);
  dds::Participant& p = *participant_;
  auto plain_odom = dds::Reader<dds::msg::Odometry>::create(p, api::kOdomTopic, dds::QosProfile::kRosDefault);
  auto plain_tf = dds::Reader<dds::msg::TFMessage>::create(p, api::kTfTopic, dds::QosProfile::kRosDefault);
  auto plain_status =
      dds::Reader<dds::msg::String>::create(p, api::kStatusTopic, dds::QosProfile::kRosDefault);
  auto plain_instruction = dds::Writer<dds::msg::String>::create(p, api::kInstructionTopic);
  ASSERT_TRUE(plain_odom && plain_tf && plain_status && plain_instruction);
  EXPECT_EQ(plain_instruction->matched_readers(), 0U);
  EXPECT_EQ(instruction_.topic(), "/robot1/robostral/instruction");
  instruct("drive to the end of the corridor");
  run(seconds(2.0));
  EXPECT_EQ(runtime_->state(), LifecycleState::kNavigating);
  EXPECT_EQ(status_last_["state"], "navigating");
  EXPECT_GT(odom_count_, 50);
  EXPECT_EQ(tf_count_, odom_count_);
  EXPECT_GT(plan_count_, 0);
  int plain = 0;
  plain_odom->take([&](const dds::msg::Odometry&, const dds_sample_info_t&) { ++plain; });
  plain_tf->take([&](const dds::msg::TFMessage&, const dds_sample_info_t&) { ++plain; });
  plain_status->take([&](const dds::msg::String&, const dds_sample_info_t&) { ++plain; });
  EXPECT_EQ(plain, 0);
}

}  // namespace
}  // namespace robostral
