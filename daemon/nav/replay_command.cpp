#include "daemon/nav/replay_command.hpp"

#include <cstdio>

namespace robostral {
namespace {

double seconds_since(Timestamp t, Timestamp start) {
  return to_seconds(t - start);
}

}  // namespace

int run_replay(const ReplayOptions& options) {
  Result<recording::ReplayReport> report = recording::replay_recording(options.files, options.tolerances);
  if (!report) {
    std::fprintf(stderr, "replay: %s\n", report.status().message().c_str());
    return 2;
  }
  std::printf("%-10s %9s %9s %13s %10s  %s\n", "stream", "compared", "differing", "max diff", "at (s)",
              "first difference");
  for (const recording::StreamComparison& s : report->streams) {
    std::printf("%-10s %9llu %9llu %13.6g ", s.stream.c_str(), static_cast<unsigned long long>(s.compared),
                static_cast<unsigned long long>(s.differing), s.max_difference);
    if (s.max_difference > 0.0) {
      std::printf("%10.3f  ", seconds_since(s.max_time, report->start));
    } else {
      std::printf("%10s  ", "-");
    }
    if (s.first_time) {
      std::printf("at %.3f s: %s\n", seconds_since(*s.first_time, report->start), s.first_detail.c_str());
    } else {
      std::printf("none\n");
    }
  }
  for (const std::string& note : report->notes) std::printf("note: %s\n", note.c_str());
  std::printf("tolerances: waypoints %g (px, m, rad), chunks %g (m, rad), commands %g (m/s, rad/s)\n",
              options.tolerances.waypoint, options.tolerances.chunk, options.tolerances.command);
  const bool differs = report->differs();
  std::printf("%s\n", differs ? "replay DIFFERS from the recording" : "replay reproduces the recording");
  return differs ? 1 : 0;
}

}  // namespace robostral
