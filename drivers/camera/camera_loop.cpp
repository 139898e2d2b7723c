#include "drivers/camera/camera_loop.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace robostral {
namespace {

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.size() != b.size() || a.type() != b.type()) return false;
  if (a.data == b.data) return true;
  const std::size_t row_bytes = static_cast<std::size_t>(a.cols) * a.elemSize();
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0) return false;
  }
  return true;
}

}  // namespace

std::string_view to_string(CameraState state) {
  switch (state) {
    case CameraState::kClosed: return "closed";
    case CameraState::kStreaming: return "streaming";
    case CameraState::kFault: return "fault";
    case CameraState::kEnded: return "ended";
  }
  return "unknown";
}

CameraLoop::CameraLoop(const CameraConfig& config, Camera& camera, FrameStore& store, const Clock& clock)
    : config_(config),
      camera_(camera),
      store_(store),
      clock_(clock),
      period_(seconds(1.0 / config.fps)),
      frozen_timeout_(seconds(config.frozen_timeout_s)),
      backoff_(seconds(config.reopen_initial_s)) {}

void CameraLoop::step(Timestamp now) {
  switch (state_) {
    case CameraState::kClosed: try_open(now); return;
    case CameraState::kFault:
      if (now >= next_open_) try_open(now);
      return;
    case CameraState::kEnded: return;
    case CameraState::kStreaming: capture(now); return;
  }
}

void CameraLoop::try_open(Timestamp now) {
  ++counters_.open_attempts;
  Status status = camera_.open();
  if (!status) {
    enter_fault(now, std::move(status));
    return;
  }
  state_ = CameraState::kStreaming;
  failures_in_row_ = 0;
  previous_ = cv::Mat();
  next_frame_ = now;
  capture(now);
}

void CameraLoop::enter_fault(Timestamp now, Status why) {
  camera_.close();
  ++counters_.faults;
  last_fault_ = std::move(why);
  state_ = CameraState::kFault;
  next_open_ = now + backoff_;
  backoff_ = std::min(backoff_ * 2, seconds(config_.reopen_max_s));
}

void CameraLoop::capture(Timestamp now) {
  if (camera_.paced()) {
    if (now < next_frame_) return;
    // Keep the cadence, but never try to catch up a backlog after a stall.
    next_frame_ = std::max(next_frame_ + period_, now);
  }
  Result<cv::Mat> image = camera_.read();
  const Timestamp stamp = clock_.now();
  if (!image) {
    if (camera_.end_of_stream()) {
      camera_.close();
      state_ = CameraState::kEnded;
      return;
    }
    ++counters_.read_failures;
    if (++failures_in_row_ >= config_.max_read_failures) enter_fault(now, image.status());
    return;
  }
  failures_in_row_ = 0;
  cv::Mat pixels = std::move(image).value();
  if (pixels.cols != config_.width || pixels.rows != config_.height || pixels.type() != CV_8UC3) {
    enter_fault(now, Status(StatusCode::kInvalidArgument,
                            camera_.describe() + ": delivered a " + std::to_string(pixels.cols) + "x" +
                                std::to_string(pixels.rows) + " image, camera.width/height say " +
                                std::to_string(config_.width) + "x" + std::to_string(config_.height) +
                                " (8-bit colour expected)"));
    return;
  }
  if (frozen_timeout_ > 0 && same_pixels(pixels, previous_)) {
    if (stamp - last_change_ > frozen_timeout_) {
      ++counters_.frozen_faults;
      enter_fault(now, Status(StatusCode::kFault, camera_.describe() + ": the image has not changed for " +
                                                      std::to_string(to_seconds(stamp - last_change_)) +
                                                      " s (frozen driver or covered lens?)"));
      return;
    }
  } else {
    last_change_ = stamp;
  }
  previous_ = pixels;
  // A good frame: the connection is healthy again, so the next loss starts with a short back-off.
  backoff_ = seconds(config_.reopen_initial_s);
  Frame frame;
  frame.id = next_id_++;
  frame.capture_time = camera_.last_capture_time().value_or(stamp);
  frame.image = std::move(pixels);
  store_.push(std::move(frame));
  ++counters_.frames;
}

}  // namespace robostral
