// A reader for the MCAP files robostral-navd writes (https://mcap.dev/spec), for replay and tests:
// reads the records in file order — schemas, channels and messages, also inside uncompressed
// chunks — and checks the data section's CRC and each chunk's CRC where the writer filled them
// (non-zero). A file cut short (a crash) yields its complete records and `complete == false`.
// Compressed chunks (lz4, zstd: other writers) are refused with a clear error.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>

#include "core/status.hpp"

namespace robostral::recording {

struct McapChannel {
  std::uint16_t id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr"
  std::string schema_name;       // "nav_msgs/msg/Odometry"
  std::string schema_encoding;   // "ros2msg"
  std::string schema_data;       // the ros2msg text
};

struct McapMessageView {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::span<const std::uint8_t> data;  // valid during the callback only
};

struct McapSummary {
  std::string profile;
  std::string library;
  std::map<std::uint16_t, McapChannel> channels;
  std::uint64_t messages = 0;
  bool complete = false;     // data end, footer and closing magic present
  bool crc_checked = false;  // the data section carried a CRC and it matched
};

// Calls on_message for every message in file order (its channel is already in summary.channels).
// A callback error stops the reading and is returned.
using McapMessageHandler = std::function<Status(const McapChannel&, const McapMessageView&)>;
Result<McapSummary> read_mcap(const std::string& path, const McapMessageHandler& on_message);

}  // namespace robostral::recording
