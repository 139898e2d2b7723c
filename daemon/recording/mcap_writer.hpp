// A minimal MCAP writer (https://mcap.dev/spec): magic, header, schema, channel and message
// records, data end (with the data section's CRC-32), footer, magic. Unchunked and without a
// summary section, which readers accept by reading the file linearly; each record is complete when
// written, so a file cut short by a crash loses at most its last record and footer.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.hpp"
#include "daemon/recording/ros2_cdr_messages.hpp"

namespace robostral::recording {

class McapWriter {
 public:
  static Result<McapWriter> open(const std::string& path);
  McapWriter(McapWriter&& other) noexcept;
  McapWriter& operator=(McapWriter&& other) noexcept;
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;
  ~McapWriter();

  // A channel for `topic` carrying CDR messages of `schema`; returns its id for write().
  Result<std::uint16_t> add_channel(std::string_view topic, const MessageSchema& schema);
  // One message; times are nanoseconds (wall clock, as ROS bags use).
  Status write(std::uint16_t channel, std::uint64_t log_time_ns, std::span<const std::uint8_t> data);
  // Ends the data section and writes the footer. Called by the destructor if not called before.
  Status close();

  std::uint64_t bytes_written() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  McapWriter(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}
  Status write_record(std::uint8_t opcode, const std::vector<std::uint8_t>& body);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::uint64_t bytes_ = 0;
  std::uint32_t crc_ = 0;                  // of every byte from the file's start up to the data end record
  std::vector<std::string> schema_names_;  // index + 1 is the schema id
  std::vector<std::uint32_t> sequence_;    // per channel, index + 1 is the channel id
  std::vector<std::uint8_t> scratch_;
};

}  // namespace robostral::recording
