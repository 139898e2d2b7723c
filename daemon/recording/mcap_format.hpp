// The MCAP container's framing, as the reader and the writer both use it
// (https://mcap.dev/spec): the magic at both ends of a file and the record opcodes we write or read.
#pragma once

#include <cstdint>

namespace robostral::recording::mcap {

inline constexpr std::uint8_t kMagic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,  // read only to refuse it: our writer never compresses
  kDataEnd = 0x0F
};

}  // namespace robostral::recording::mcap
