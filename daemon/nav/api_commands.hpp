// The robostral-nav subcommands that talk to a running daemon over DDS: instruct, cancel, estop,
// release, teleop, status and top. add_api_commands() registers them on the command line;
// run_api_command() runs the one that was parsed (exit code 0, or 1 with a message on stderr).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "daemon/nav/api_client.hpp"

namespace robostral::nav {

struct ApiCommandOptions {
  ApiClientOptions client;
  std::string text;                     // instruct
  bool wait = false;                    // instruct --wait: until the episode ends
  double wait_limit_s = 0.0;            // instruct --wait-limit: 0 waits for ever
  double vx = 0.0, vy = 0.0, wz = 0.0;  // teleop
  double for_s = 1.0;
  double rate_hz = 20.0;
  bool once = false;  // top --once

  CLI::App* instruct = nullptr;
  CLI::App* cancel = nullptr;
  CLI::App* estop = nullptr;
  CLI::App* release = nullptr;
  CLI::App* teleop = nullptr;
  CLI::App* status = nullptr;
  CLI::App* top = nullptr;
};

void add_api_commands(CLI::App& app, ApiCommandOptions& options);
// Returns the exit code, or -1 when none of these subcommands was given.
int run_api_command(const ApiCommandOptions& options);

}  // namespace robostral::nav
