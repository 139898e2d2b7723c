// TeleopCommand: a manual-driving command from the io thread (/robostral/teleop) to the control
// loop. The loop follows it instead of the chunks while new ones keep arriving and releases it after
// controller.teleop_timeout_s of silence; the limits and the safety supervisor apply as to chunks.
#pragma once

#include <cstdint>

#include "core/se2.hpp"

namespace robostral {

struct TeleopCommand {
  // Incremented by the writer for every command: the loop tells a new command from the same one
  // read again, and the timeout restarts only on a new one.
  std::uint64_t seq = 0;
  Twist2 twist;  // body twist asked for (before limits)
};

}  // namespace robostral
