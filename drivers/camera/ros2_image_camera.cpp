#include "drivers/camera/ros2_image_camera.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "drivers/dds/ros_conversions.hpp"

namespace robostral {
namespace {

std::string_view type_name(Ros2ImageMessage message) {
  return message == Ros2ImageMessage::kCompressed ? "sensor_msgs/CompressedImage" : "sensor_msgs/Image";
}

void assign_bytes(const dds_sequence_uint8& data, std::vector<std::uint8_t>& out) {
  // assign() reuses the buffer's capacity, so steady streaming does not allocate.
  if (data._length == 0 || data._buffer == nullptr) {
    out.clear();
    return;
  }
  out.assign(data._buffer, data._buffer + data._length);
}

void fill(const dds::msg::CompressedImage& sample, Ros2ImageBytes& out) {
  out.message = Ros2ImageMessage::kCompressed;
  out.encoding = sample.format != nullptr ? sample.format : "";
  out.width = out.height = out.step = 0;
  assign_bytes(sample.data, out.data);
}

void fill(const dds::msg::Image& sample, Ros2ImageBytes& out) {
  out.message = Ros2ImageMessage::kRaw;
  out.encoding = sample.encoding != nullptr ? sample.encoding : "";
  out.width = sample.width;
  out.height = sample.height;
  out.step = sample.step;
  assign_bytes(sample.data, out.data);
}

}  // namespace

Result<std::unique_ptr<Ros2ImageCamera>> Ros2ImageCamera::create(const CameraConfig& config,
                                                                 dds::Participant& participant,
                                                                 dds::IoLoop& loop) {
  if (config.message != "compressed" && config.message != "raw") {
    return Status(StatusCode::kInvalidArgument,
                  "camera.message: '" + config.message + "' for " + config.topic + " (compressed or raw)");
  }
  std::unique_ptr<Ros2ImageCamera> camera(new Ros2ImageCamera(config, loop));
  dds_entity_t reader = 0;
  // Sensor-data QoS (best effort) matches camera drivers that publish reliable or best effort.
  if (camera->message_ == Ros2ImageMessage::kCompressed) {
    auto created = dds::Reader<dds::msg::CompressedImage>::create(participant, config.topic);
    if (!created) return Status(created.status().code(), "camera.topic: " + created.status().message());
    camera->compressed_reader_ = std::move(created).value();
    reader = camera->compressed_reader_.handle();
  } else {
    auto created = dds::Reader<dds::msg::Image>::create(participant, config.topic);
    if (!created) return Status(created.status().code(), "camera.topic: " + created.status().message());
    camera->raw_reader_ = std::move(created).value();
    reader = camera->raw_reader_.handle();
  }
  if (Status added = loop.add(*camera, {reader}); !added) return added;
  return camera;
}

Ros2ImageCamera::Ros2ImageCamera(const CameraConfig& config, dds::IoLoop& loop)
    : config_(config),
      message_(config.message == "raw" ? Ros2ImageMessage::kRaw : Ros2ImageMessage::kCompressed),
      loop_(loop),
      wait_(seconds(1.0 / config.fps)),
      max_stamp_age_(seconds(config.max_stamp_age_s)) {}

Ros2ImageCamera::~Ros2ImageCamera() {
  loop_.remove(*this);
}

std::string Ros2ImageCamera::describe() const {
  return "ROS 2 topic " + config_.topic + " (" + std::string(type_name(message_)) + ")";
}

Status Ros2ImageCamera::open() {
  std::lock_guard<std::mutex> lock(mutex_);
  fresh_ = false;
  return Status::ok();
}

void Ros2ImageCamera::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  fresh_ = false;
}

Ros2CameraCounters Ros2ImageCamera::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

std::uint32_t Ros2ImageCamera::matched_publishers() const {
  return message_ == Ros2ImageMessage::kCompressed ? compressed_reader_.matched_writers()
                                                   : raw_reader_.matched_writers();
}

Timestamp Ros2ImageCamera::step(Timestamp now) {
  if (message_ == Ros2ImageMessage::kCompressed) {
    compressed_reader_.take(
        [&](const dds::msg::CompressedImage& s, const dds_sample_info_t&) { store(s, now); });
  } else {
    raw_reader_.take([&](const dds::msg::Image& s, const dds_sample_info_t&) { store(s, now); });
  }
  return dds::kNoDeadline;
}

template <typename Sample>
void Ros2ImageCamera::store(const Sample& sample, Timestamp now) {
  fill(sample, incoming_);
  std::optional<Timestamp> from_header;
  if (max_stamp_age_ > 0) {
    from_header = ros2_capture_time(now, dds::from_ros_time(sample.header.stamp),
                                    dds::from_ros_time(dds::ros_now()), max_stamp_age_);
  }
  // Strictly increasing: frame ids and the planner's "cam0/<capture-ns>" names rely on it, and a
  // switch between header and arrival stamps must not reorder frames.
  incoming_.capture_time = std::max(from_header.value_or(now), last_stamp_ + 1);
  last_stamp_ = incoming_.capture_time;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.received;
    if (!from_header) ++counters_.arrival_stamped;
    if (fresh_) ++counters_.overwritten;
    std::swap(slot_, incoming_);
    fresh_ = true;
  }
  arrived_.notify_one();
}

Result<cv::Mat> Ros2ImageCamera::read() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!arrived_.wait_for(lock, std::chrono::nanoseconds(wait_), [this] { return fresh_; })) {
      return Status(StatusCode::kUnavailable, describe() + ": no new image for " +
                                                  std::to_string(to_seconds(wait_)) +
                                                  " s (is the publisher running? check with 'ros2 topic hz " +
                                                  config_.topic + "', and that it is on this dds.domain_id)");
    }
    std::swap(work_, slot_);
    fresh_ = false;
  }
  Ros2ImageRejection why = Ros2ImageRejection::kNone;
  Result<cv::Mat> image = decode_ros2_image(work_, why);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!image) {
    switch (why) {
      case Ros2ImageRejection::kBadSize: ++counters_.bad_size; break;
      case Ros2ImageRejection::kUnknownEncoding: ++counters_.unknown_encoding; break;
      case Ros2ImageRejection::kUndecodable: ++counters_.undecodable; break;
      case Ros2ImageRejection::kNone: break;
    }
    return Status(image.status().code(),
                  describe() + ": " + image.status().message() + " (" + std::string(to_string(why)) + ")");
  }
  ++counters_.delivered;
  last_capture_ = work_.capture_time;
  return image;
}

}  // namespace robostral
