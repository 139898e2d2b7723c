// bench_recording: the recorder's work on the io thread (docs/benchmarks.md, section recording):
// one control tick's /odom and /cmd_vel (CDR encoding + MCAP write, buffered into a file), and one
// 640x480 camera frame's JPEG encoding at the recording quality.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "daemon/recording/recorder.hpp"
#include "daemon/recording/ros2_cdr_messages.hpp"

namespace robostral::recording {
namespace {

void BM_RecordControlTick(benchmark::State& state) {
  RecordingConfig config;
  config.directory = "/tmp/robostral-bench-recording-" + std::to_string(getpid());
  config.max_file_mb = 64.0;
  config.max_files = 2;
  Recorder recorder(config, "bench");
  const auto odom = recorder.add_topic("/odom", odometry_schema());
  const auto cmd = recorder.add_topic("/cmd_vel", twist_stamped_schema());
  Timestamp t = seconds(1.0);
  BaseState base;
  base.twist = {0.3, 0.0, 0.2};
  for (auto _ : state) {
    t += millis(10);
    base.pose.x += 0.003;
    const RosTime stamp = RosTime::from_nanos(t);
    benchmark::DoNotOptimize(recorder.write(odom, static_cast<std::uint64_t>(t),
                                            encode_odometry(stamp, "odom", "base_link", base)));
    benchmark::DoNotOptimize(recorder.write(cmd, static_cast<std::uint64_t>(t),
                                            encode_twist_stamped(stamp, "base_link", base.twist)));
  }
  (void)recorder.close();
  std::filesystem::remove_all(config.directory);
}
BENCHMARK(BM_RecordControlTick);

void BM_EncodeFrameJpeg(benchmark::State& state) {
  cv::Mat frame(480, 640, CV_8UC3);
  cv::randn(frame, cv::Scalar(110, 120, 130), cv::Scalar(30, 30, 30));  // sensor-noise-like detail
  std::vector<std::uint8_t> jpeg;
  for (auto _ : state) {
    cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, 80});
    benchmark::DoNotOptimize(jpeg.data());
  }
  state.counters["bytes"] = static_cast<double>(jpeg.size());
}
BENCHMARK(BM_EncodeFrameJpeg)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace robostral::recording

BENCHMARK_MAIN();
