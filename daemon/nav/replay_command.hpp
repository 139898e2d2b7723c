// `robostral-nav replay FILE...`: re-runs a recording's VLM answers through the parser, validator,
// policy and controller (daemon/recording/replay.hpp) and prints, per stream, how many values were
// compared, the largest and the first difference with its time. Exit 0 when everything is within
// the tolerances, 1 when something differs, 2 when the recording cannot be replayed.
#pragma once

#include <string>
#include <vector>

#include "daemon/recording/replay.hpp"

namespace robostral {

struct ReplayOptions {
  std::vector<std::string> files;  // one recording's files, in rotation order
  recording::ReplayTolerances tolerances;
};

int run_replay(const ReplayOptions& options);

}  // namespace robostral
