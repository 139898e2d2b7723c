// libFuzzer target: the MCAP writer and reader round trip. The input is cut into messages (a byte
// picks one of three channels, two bytes give a length); they are written to a file and read back,
// and every message must come back on its channel, in order, with its bytes and time. Then the same
// file is cut at an input-chosen length: the reader must return what is complete or an error.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "daemon/recording/mcap_reader.hpp"
#include "daemon/recording/mcap_writer.hpp"

using namespace robostral;
using namespace robostral::recording;

namespace {

struct Written {
  std::uint16_t channel;
  std::uint64_t time;
  std::vector<std::uint8_t> data;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/robostral-mcap-fuzz-" + std::to_string(getpid()) + ".mcap";
  std::vector<Written> written;
  {
    Result<McapWriter> writer = McapWriter::open(path);
    if (!writer) __builtin_trap();
    const std::uint16_t channels[] = {writer->add_channel("/a", string_schema()).value(),
                                      writer->add_channel("/odom", odometry_schema()).value(),
                                      writer->add_channel("/path", path_schema()).value()};
    std::size_t at = 0;
    while (at + 3 <= size) {
      const std::uint16_t channel = channels[data[at] % 3];
      const std::size_t length = std::min<std::size_t>(size - at - 3, data[at + 1] | (data[at + 2] << 8));
      at += 3;
      written.push_back({channel, written.size() * 1000u, {data + at, data + at + length}});
      at += length;
      if (!writer->write(channel, written.back().time, written.back().data)) __builtin_trap();
    }
    if (!writer->close()) __builtin_trap();
  }
  std::size_t next = 0;
  const Result<McapSummary> summary = read_mcap(path, [&](const McapChannel&, const McapMessageView& m) {
    if (next >= written.size()) __builtin_trap();
    const Written& w = written[next++];
    if (m.channel != w.channel || m.log_time != w.time || m.data.size() != w.data.size() ||
        !std::equal(m.data.begin(), m.data.end(), w.data.begin())) {
      __builtin_trap();
    }
    return Status::ok();
  });
  if (!summary || !summary->complete || !summary->crc_checked || next != written.size()) __builtin_trap();
  // A file cut short (a crash while recording): whatever the reader returns, it must not misbehave.
  if (size > 0) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    std::vector<std::uint8_t> bytes(1 << 20);
    const std::size_t total = std::fread(bytes.data(), 1, bytes.size(), file);
    std::fclose(file);
    const std::size_t cut = total * data[0] / 256;
    file = std::fopen(path.c_str(), "wb");
    std::fwrite(bytes.data(), 1, cut, file);
    std::fclose(file);
    static_cast<void>(
        read_mcap(path, [](const McapChannel&, const McapMessageView&) { return Status::ok(); }));
  }
  std::remove(path.c_str());
  return 0;
}
