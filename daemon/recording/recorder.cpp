#include "daemon/recording/recorder.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

namespace robostral::recording {

Recorder::Recorder(RecordingConfig config, std::string name)
    : config_(std::move(config)), name_(std::move(name)) {}

std::uint16_t Recorder::add_topic(std::string topic, const MessageSchema& schema) {
  topics_.emplace_back(std::move(topic), &schema);
  per_channel_.push_back(0);
  return static_cast<std::uint16_t>(topics_.size());
}

Status Recorder::open_next() {
  std::error_code ec;
  std::filesystem::create_directories(config_.directory, ec);
  if (ec) {
    return Status(StatusCode::kIoError,
                  config_.directory + ": cannot create the recording directory: " + ec.message());
  }
  char index[16];
  std::snprintf(index, sizeof(index), "%04d", next_index_++);
  const std::string path = config_.directory + "/" + name_ + "-" + index + ".mcap";
  Result<McapWriter> writer = McapWriter::open(path);
  if (!writer) return writer.status();
  // Channels are added in registration order, so channel ids stay the same in every file.
  for (const auto& [topic, schema] : topics_) {
    if (Result<std::uint16_t> id = writer->add_channel(topic, *schema); !id) return id.status();
  }
  for (const Latched& message : latched_) {
    if (Status s = writer->write(message.channel, message.log_time_ns, message.data); !s) return s;
    ++messages_;
    ++per_channel_[message.channel - 1];
  }
  writer_.emplace(std::move(writer).value());
  files_.push_back(path);
  while (files_.size() > static_cast<std::size_t>(config_.max_files)) {
    std::filesystem::remove(files_.front(), ec);
    files_.pop_front();
  }
  return Status::ok();
}

Status Recorder::open_or_rotate() {
  const auto max_bytes = static_cast<std::uint64_t>(config_.max_file_mb * 1024.0 * 1024.0);
  if (writer_ && writer_->bytes_written() >= max_bytes) {
    Status closed = writer_->close();
    writer_.reset();
    if (!closed) return closed;
  }
  if (!writer_) return open_next();
  return Status::ok();
}

Status Recorder::write(std::uint16_t channel, std::uint64_t log_time_ns, std::span<const std::uint8_t> data) {
  if (Status s = open_or_rotate(); !s) return s;
  if (Status s = writer_->write(channel, log_time_ns, data); !s) return s;
  ++messages_;
  ++per_channel_[channel - 1];
  return Status::ok();
}

Status Recorder::write_latched(std::uint16_t channel, std::uint64_t log_time_ns,
                               std::vector<std::uint8_t> data) {
  if (channel == 0 || channel > per_channel_.size()) {
    return Status(StatusCode::kInvalidArgument, "recording: no channel " + std::to_string(channel));
  }
  // Latched first: a file that this write opens then starts with it, and holds it once.
  std::erase_if(latched_, [channel](const Latched& m) { return m.channel == channel; });
  latched_.push_back({channel, log_time_ns, data});
  const int opened_before = next_index_;
  if (Status s = open_or_rotate(); !s) return s;
  if (next_index_ != opened_before) return Status::ok();  // the new file starts with it
  return write(channel, log_time_ns, data);
}

Status Recorder::close() {
  if (!writer_) return Status::ok();
  Status s = writer_->close();
  writer_.reset();
  return s;
}

}  // namespace robostral::recording
