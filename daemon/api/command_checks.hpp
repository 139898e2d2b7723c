// The checks every command from DDS passes before it reaches the runtime (issue 10): instruction
// size and encoding, finite teleop values, and a per-topic rate limit. Each rejection has a reason
// that the API counts and reports in /robostral/status. Pure functions and a small value type.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/se2.hpp"
#include "core/time.hpp"

namespace robostral::api {

enum class RejectReason : std::uint8_t {
  kEmpty,         // an empty (or all-blank) instruction
  kTooLong,       // longer than api.max_instruction_bytes
  kInvalidUtf8,   // not valid UTF-8
  kControlChars,  // control characters other than tab and newline
  kNonFinite,     // a teleop twist with NaN or infinity
  kRateLimited,   // more commands on the topic than api.command_rate_hz / burst allow
  kRefused,       // the runtime refused it (e-stop, fault, not active)
};
inline constexpr std::size_t kRejectReasonCount = 7;
std::string_view to_string(RejectReason reason);

struct RejectCounters {
  std::array<std::uint64_t, kRejectReasonCount> counts{};
  void add(RejectReason reason) { ++counts[static_cast<std::size_t>(reason)]; }
  std::uint64_t of(RejectReason reason) const { return counts[static_cast<std::size_t>(reason)]; }
  std::uint64_t total() const;
};

// Strict UTF-8: no overlong forms, no surrogates, nothing above U+10FFFF.
bool valid_utf8(std::string_view text);

// The reason an instruction is refused before it reaches the runtime, or nothing when it passes.
bool check_instruction(std::string_view text, std::size_t max_bytes, RejectReason& reason);

bool finite(const Twist2& twist);

// Allows `burst` commands at once and `rate_hz` per second sustained.
class TokenBucket {
 public:
  TokenBucket(double rate_hz, int burst) : rate_hz_(rate_hz), burst_(burst), tokens_(burst) {}
  bool allow(Timestamp now);

 private:
  double rate_hz_;
  double burst_;
  double tokens_;
  Timestamp last_ = 0;
  bool started_ = false;
};

}  // namespace robostral::api
