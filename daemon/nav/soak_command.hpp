// `robostral-nav soak --minutes N`: runs robostral-navd in simulation as a child process for N
// minutes, instructs its episodes one after another, injects faults at random (seeded, from the
// table in soak_faults.hpp) with their clear and, where one latches, a release, and samples the
// daemon's status, diagnostics, log and resident memory. At the end it stops the daemon with
// SIGTERM and prints the report (also DIR/soak-report.json). Exit 1 on a daemon crash or non-zero
// exit, a missed-deadline fault, memory growth above the bound, an unresponsive daemon or a fault it
// did not recover from; 2 when the soak could not be set up.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

namespace robostral::nav {

// The default bound on VmRSS growth after the warm-up. The daemon settles near 200 MB in
// simulation; what still moves after the warm-up is the allocator's arenas and the recorder's
// buffers (a few MB over 3 minutes). A 3-minute soak (45 s warm-up) catches a leak of about
// 120 kB/s with it: a kilobyte per control tick, or a camera frame a second.
inline constexpr double kDefaultMemoryGrowthMb = 16.0;

struct SoakOptions {
  double minutes = 0.0;
  std::uint64_t seed = 1;
  std::string scene = "apartment";
  int domain = 220;
  std::string out_dir = "soak";
  double memory_growth_mb = kDefaultMemoryGrowthMb;
  std::string navd;          // empty: robostral-navd next to this executable
  std::size_t episodes = 8;  // sampled, then run in turn
  double warmup_s = -1.0;    // < 0: a quarter of the run, at least 5 s and at most 60 s
};

CLI::App* add_soak_command(CLI::App& app, SoakOptions& options);
int run_soak(const SoakOptions& options);

}  // namespace robostral::nav
