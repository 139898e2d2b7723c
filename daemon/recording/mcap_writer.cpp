#include "daemon/recording/mcap_writer.hpp"

#include <cerrno>
#include <cstring>

#include "daemon/recording/crc32.hpp"
#include "daemon/recording/mcap_format.hpp"

namespace robostral::recording {
namespace {

using namespace mcap;  // the format's constants

template <typename T>
void put(std::vector<std::uint8_t>& out, T value) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));  // MCAP is little-endian, as is every target we run on
}

void put_string(std::vector<std::uint8_t>& out, std::string_view text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}

}  // namespace

Result<McapWriter> McapWriter::open(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    return Status(StatusCode::kIoError, path + ": cannot create recording: " + std::strerror(errno));
  }
  McapWriter writer(file, path);
  if (std::fwrite(kMagic, 1, sizeof(kMagic), file) != sizeof(kMagic)) {
    return Status(StatusCode::kIoError, path + ": cannot write recording: " + std::strerror(errno));
  }
  writer.bytes_ = sizeof(kMagic);
  writer.crc_ = crc32_update(0, kMagic, sizeof(kMagic));
  std::vector<std::uint8_t> header;
  put_string(header, "ros2");
  put_string(header, "robostral-navd");
  if (Status s = writer.write_record(kHeader, header); !s) return s;
  return writer;
}

McapWriter::McapWriter(McapWriter&& other) noexcept
    : file_(other.file_),
      path_(std::move(other.path_)),
      bytes_(other.bytes_),
      crc_(other.crc_),
      schema_names_(std::move(other.schema_names_)),
      sequence_(std::move(other.sequence_)) {
  other.file_ = nullptr;
}

McapWriter& McapWriter::operator=(McapWriter&& other) noexcept {
  if (this != &other) {
    (void)close();
    file_ = other.file_;
    path_ = std::move(other.path_);
    bytes_ = other.bytes_;
    crc_ = other.crc_;
    schema_names_ = std::move(other.schema_names_);
    sequence_ = std::move(other.sequence_);
    other.file_ = nullptr;
  }
  return *this;
}

McapWriter::~McapWriter() {
  (void)close();
}

Status McapWriter::write_record(std::uint8_t opcode, const std::vector<std::uint8_t>& body) {
  if (file_ == nullptr) return Status(StatusCode::kFault, path_ + ": recording is closed");
  std::uint8_t prefix[9];
  prefix[0] = opcode;
  const auto length = static_cast<std::uint64_t>(body.size());
  std::memcpy(prefix + 1, &length, sizeof(length));
  if (std::fwrite(prefix, 1, sizeof(prefix), file_) != sizeof(prefix) ||
      std::fwrite(body.data(), 1, body.size(), file_) != body.size()) {
    return Status(StatusCode::kIoError, path_ + ": write failed: " + std::strerror(errno));
  }
  bytes_ += sizeof(prefix) + body.size();
  crc_ = crc32_update(crc_, prefix, sizeof(prefix));
  crc_ = crc32_update(crc_, body.data(), body.size());
  return Status::ok();
}

Result<std::uint16_t> McapWriter::add_channel(std::string_view topic, const MessageSchema& schema) {
  std::uint16_t schema_id = 0;
  for (std::size_t i = 0; i < schema_names_.size(); ++i) {
    if (schema_names_[i] == schema.name) schema_id = static_cast<std::uint16_t>(i + 1);
  }
  if (schema_id == 0) {
    schema_names_.emplace_back(schema.name);
    schema_id = static_cast<std::uint16_t>(schema_names_.size());
    std::vector<std::uint8_t> record;
    put(record, schema_id);
    put_string(record, schema.name);
    put_string(record, "ros2msg");
    put_string(record, schema.definition);  // data: u32 length + bytes, the same layout as a string
    if (Status s = write_record(kSchema, record); !s) return s;
  }
  sequence_.push_back(0);
  const auto channel_id = static_cast<std::uint16_t>(sequence_.size());
  std::vector<std::uint8_t> record;
  put(record, channel_id);
  put(record, schema_id);
  put_string(record, topic);
  put_string(record, "cdr");
  put(record, std::uint32_t{0});  // metadata: an empty map
  if (Status s = write_record(kChannel, record); !s) return s;
  return channel_id;
}

Status McapWriter::write(std::uint16_t channel, std::uint64_t log_time_ns,
                         std::span<const std::uint8_t> data) {
  if (channel == 0 || channel > sequence_.size()) {
    return Status(StatusCode::kInvalidArgument, path_ + ": no channel " + std::to_string(channel));
  }
  scratch_.clear();
  put(scratch_, channel);
  put(scratch_, sequence_[channel - 1]++);
  put(scratch_, log_time_ns);
  put(scratch_, log_time_ns);  // publish time
  scratch_.insert(scratch_.end(), data.begin(), data.end());
  return write_record(kMessage, scratch_);
}

Status McapWriter::close() {
  if (file_ == nullptr) return Status::ok();
  std::vector<std::uint8_t> data_end;
  put(data_end, crc_);  // of the magic, header and data records before it
  Status status = write_record(kDataEnd, data_end);
  std::vector<std::uint8_t> footer;
  put(footer, std::uint64_t{0});  // no summary section
  put(footer, std::uint64_t{0});  // no summary offset section
  put(footer, std::uint32_t{0});  // no summary CRC
  if (status) status = write_record(kFooter, footer);
  if (status && std::fwrite(kMagic, 1, sizeof(kMagic), file_) != sizeof(kMagic)) {
    status = Status(StatusCode::kIoError, path_ + ": write failed: " + std::strerror(errno));
  }
  if (std::fclose(file_) != 0 && status) {
    status = Status(StatusCode::kIoError, path_ + ": close failed: " + std::strerror(errno));
  }
  file_ = nullptr;
  return status;
}

}  // namespace robostral::recording
