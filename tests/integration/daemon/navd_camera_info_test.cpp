// robostral-navd with `camera.source: ros2` takes its camera's intrinsics from the driver's
// CameraInfo at start-up: a fake camera node on loopback DDS publishes CameraInfo (reliable,
// volatile, beside every image, as ROS camera drivers do) and JPEG CompressedImages; the daemon logs
// the intrinsics it uses and records them in /robostral/config. Intrinsics in the file win (the
// topic is not read); a CameraInfo of another size, or none at all, leaves the default 65° field of
// view. DDS domains 181, 182, 183 and 185.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thread>
#include <vector>

#include "daemon/recording/mcap_reader.hpp"
#include "daemon/recording/ros2_cdr_decoders.hpp"
#include "drivers/dds/dds_endpoint.hpp"
#include "drivers/dds/ros_conversions.hpp"
#include "tests/integration/daemon/navd_process.hpp"
#include "tests/integration/drivers/dds_test_support.hpp"

namespace robostral {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr const char* kImageTopic = "/cam/image_raw/compressed";
constexpr const char* kInfoTopic = "/cam/camera_info";

// A camera driver: CameraInfo and a JPEG image every 50 ms on its own thread until destroyed.
class FakeCameraNode {
 public:
  FakeCameraNode(int domain, std::uint32_t info_width, std::uint32_t info_height)
      : participant_(dds::testing::loopback_participant(domain)),
        jpeg_(encoded_test_image()),
        distortion_{-0.1, 0.02, 0.001, -0.002, 0.003},
        info_width_(info_width),
        info_height_(info_height) {
    if (!participant_) return;
    auto info = dds::Writer<dds::msg::CameraInfo>::create(*participant_, kInfoTopic);
    auto image = dds::Writer<dds::msg::CompressedImage>::create(*participant_, kImageTopic);
    EXPECT_TRUE(info && image);
    if (!info || !image) return;
    info_ = std::move(*info);
    image_ = std::move(*image);
    thread_ = std::thread([this] { publish(); });
  }
  ~FakeCameraNode() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  FakeCameraNode(const FakeCameraNode&) = delete;
  FakeCameraNode& operator=(const FakeCameraNode&) = delete;

 private:
  static std::vector<std::uint8_t> encoded_test_image() {
    std::vector<std::uint8_t> bytes;
    EXPECT_TRUE(cv::imencode(".jpg", cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(40, 120, 200)), bytes));
    return bytes;
  }

  void publish() {
    while (!stop_) {
      const dds::msg::Time stamp = dds::ros_now();
      dds::msg::CameraInfo info{};
      info.header.stamp = stamp;
      info.header.frame_id = const_cast<char*>("cam_optical_frame");
      info.width = info_width_;
      info.height = info_height_;
      info.distortion_model = const_cast<char*>("plumb_bob");
      info.d._length = info.d._maximum = static_cast<std::uint32_t>(distortion_.size());
      info.d._buffer = distortion_.data();
      const double k[9] = {52.5, 0.0, 31.25, 0.0, 51.75, 23.5, 0.0, 0.0, 1.0};
      std::copy(std::begin(k), std::end(k), std::begin(info.k));
      info.r[0] = info.r[4] = info.r[8] = 1.0;
      EXPECT_TRUE(info_.write(info).is_ok());

      dds::msg::CompressedImage image{};
      image.header.stamp = stamp;
      image.header.frame_id = const_cast<char*>("cam_optical_frame");
      image.format = const_cast<char*>("jpeg");
      image.data._length = image.data._maximum = static_cast<std::uint32_t>(jpeg_.size());
      image.data._buffer = jpeg_.data();
      EXPECT_TRUE(image_.write(image).is_ok());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  std::unique_ptr<dds::Participant> participant_;
  dds::Writer<dds::msg::CameraInfo> info_;  // reliable, volatile: what camera drivers publish
  dds::Writer<dds::msg::CompressedImage> image_;
  std::vector<std::uint8_t> jpeg_;
  std::vector<double> distortion_;
  std::uint32_t info_width_;
  std::uint32_t info_height_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class NavdCameraInfo : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::path(::testing::TempDir()) / ("navd-camera-info-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "recordings");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Starts the daemon on `domain`, waits until it is ready, stops it and returns its log; the
  // recorded intrinsics land in recorded_.
  std::string run_daemon(int domain, const std::string& camera_extra) {
    const fs::path config = dir_ / "navd.yaml";
    std::ofstream(config) << "platform: {type: sim, name: camera-info}\n"
                          << "camera: {source: ros2, topic: " << kImageTopic << ", width: " << kWidth
                          << ", height: " << kHeight << ", fps: 20" << camera_extra << "}\n"
                          << "dds: {enabled: true, domain_id: " << domain
                          << ", interface: lo, multicast: false, peers: [127.0.0.1]}\n"
                          << "recording: {enabled: true, directory: " << (dir_ / "recordings").string()
                          << "}\n"
                          << "rt: {lock_memory: false}\n";
    testing::NavdProcess navd;
    EXPECT_TRUE(navd.start(ROBOSTRAL_NAVD, config.string(), (dir_ / "navd.log").string()));
    EXPECT_TRUE(navd.wait_for_log("robostral-navd ready", std::chrono::seconds(30))) << navd.log();
    navd.signal(SIGTERM);
    EXPECT_EQ(navd.wait_exit(std::chrono::seconds(10)), 0) << navd.log();
    recorded_ = recorded_intrinsics();
    return navd.log();
  }

  // camera.geometry.intrinsics of the recording's /robostral/config.
  nlohmann::json recorded_intrinsics() const {
    for (const fs::directory_entry& file : fs::directory_iterator(dir_ / "recordings")) {
      if (file.path().extension() != ".mcap") continue;
      nlohmann::json found;
      const auto read = recording::read_mcap(file.path().string(), [&](const recording::McapChannel& channel,
                                                                       const recording::McapMessageView& m) {
        if (channel.topic != "/robostral/config" || !found.is_null()) return Status::ok();
        Result<std::string> text = recording::decode_string(m.data);
        if (!text) return text.status();
        found = nlohmann::json::parse(*text).at("camera").at("geometry").at("intrinsics");
        return Status::ok();
      });
      EXPECT_TRUE(read) << read.status().message();
      if (!found.is_null()) return found;
    }
    ADD_FAILURE() << "no /robostral/config recorded under " << (dir_ / "recordings").string();
    return {};
  }

  static double default_focal_length() { return kWidth / (2.0 * std::tan(65.0 * std::numbers::pi / 360.0)); }

  fs::path dir_;
  nlohmann::json recorded_;
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(NavdCameraInfo, TakesTheIntrinsicsOfTheDriversCameraInfo) {
  FakeCameraNode camera(181, kWidth, kHeight);
  const std::string log = run_daemon(181, "");
  EXPECT_TRUE(contains(log,
                       "camera: intrinsics from /cam/camera_info: fx=52.500 fy=51.750 cx=31.250 cy=23.500 "
                       "distortion=[-0.1, 0.02, 0.001, -0.002, 0.003]"))
      << log;
  ASSERT_TRUE(recorded_.is_object()) << recorded_.dump();
  EXPECT_DOUBLE_EQ(recorded_["fx"].get<double>(), 52.5) << recorded_.dump();
  EXPECT_DOUBLE_EQ(recorded_["fy"].get<double>(), 51.75);
  EXPECT_DOUBLE_EQ(recorded_["cx"].get<double>(), 31.25);
  EXPECT_DOUBLE_EQ(recorded_["cy"].get<double>(), 23.5);
  EXPECT_EQ(recorded_["distortion"].get<std::vector<double>>(),
            (std::vector<double>{-0.1, 0.02, 0.001, -0.002, 0.003}));
}

TEST_F(NavdCameraInfo, IntrinsicsInTheFileWin) {
  FakeCameraNode camera(182, kWidth, kHeight);
  const std::string log = run_daemon(182, ", intrinsics: {fx: 40, fy: 41, cx: 30, cy: 22}");
  EXPECT_TRUE(
      contains(log, "camera: intrinsics from camera.intrinsics (fx=40.000 fy=41.000 cx=30.000 cy=22.000"))
      << log;
  EXPECT_TRUE(contains(log, "/cam/camera_info not read")) << log;
  EXPECT_FALSE(contains(log, "intrinsics from /cam/camera_info")) << log;
  ASSERT_TRUE(recorded_.is_object()) << recorded_.dump();
  EXPECT_DOUBLE_EQ(recorded_["fx"].get<double>(), 40.0) << recorded_.dump();
  EXPECT_DOUBLE_EQ(recorded_["cy"].get<double>(), 22.0);
}

TEST_F(NavdCameraInfo, ACameraInfoOfAnotherSizeKeepsTheDefault) {
  FakeCameraNode camera(183, 2 * kWidth, 2 * kHeight);
  const std::string log = run_daemon(183, "");
  EXPECT_TRUE(contains(log,
                       "camera: CameraInfo on /cam/camera_info not used: CameraInfo is 128x96, "
                       "camera.width x camera.height 64x48; default intrinsics"))
      << log;
  ASSERT_TRUE(recorded_.is_object()) << recorded_.dump();
  EXPECT_NEAR(recorded_["fx"].get<double>(), default_focal_length(), 1e-9) << recorded_.dump();
  EXPECT_TRUE(recorded_["distortion"].empty());
}

TEST_F(NavdCameraInfo, NoCameraInfoInTimeKeepsTheDefault) {
  const std::string log = run_daemon(185, ", camera_info_timeout_s: 0.5");
  EXPECT_TRUE(contains(log,
                       "camera: CameraInfo on /cam/camera_info not used: no CameraInfo within 0.5 s "
                       "(0 publishers matched); default intrinsics"))
      << log;
  ASSERT_TRUE(recorded_.is_object()) << recorded_.dump();
  EXPECT_NEAR(recorded_["fx"].get<double>(), default_focal_length(), 1e-9) << recorded_.dump();
}

}  // namespace
}  // namespace robostral
