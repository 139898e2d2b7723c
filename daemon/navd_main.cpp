// robostral-navd: the on-robot navigation daemon.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

#include "daemon/config/daemon_config.hpp"
#include "daemon/navd.hpp"
#include "daemon/runtime/safe_stop.hpp"
#include "daemon/service/command_line.hpp"
#include "daemon/simulation/simulation_mode.hpp"

namespace {

constexpr int kExitConfigError = 2;

int check_config(const std::string& path) {
  const robostral::Result<robostral::DaemonConfig> config = robostral::load_config(path);
  if (!config) {
    std::fprintf(stderr, "%s\n", config.status().message().c_str());
    return kExitConfigError;
  }
  if (config->simulation.enabled) {
    const std::string unavailable = robostral::simulation_unavailable_reason();
    if (!unavailable.empty()) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), unavailable.c_str());
      return kExitConfigError;
    }
  }
  std::printf("%s: configuration is valid (platform %s)\n", path.c_str(), config->platform.type.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"robostral-navd: the Robostral Navigate on-robot runtime"};
  robostral::CommonOptions common;
  robostral::add_common_options(app, "robostral-navd", common);
  std::string check_path;
  robostral::NavdOptions options;
  auto* check =
      app.add_option("--check-config", check_path, "Validate a configuration file and exit (0 valid, 2 not)");
  auto* run = app.add_option("--config", options.config_path, "Run the daemon with this configuration file");
  app.add_option("--instruct", options.instruction,
                 "Start an episode with this instruction once the robot is active");
  app.add_flag("--exit-when-idle", options.exit_when_idle,
               "Exit once that episode has ended (scripts and tests)");
  bool safe_stop = false;
  auto* stop =
      app.add_flag("--safe-stop", safe_stop,
                   "With --config: open the platform alone, send its stop for 0.5 s and exit (systemd's "
                   "ExecStopPost, after a crash too)");
  check->excludes(run);
  check->excludes(stop);
  if (const std::optional<int> exit = robostral::parse_command_line(app, common, argc, argv)) return *exit;
  if (!check_path.empty()) return check_config(check_path);
  if (options.config_path.empty()) {
    std::fprintf(stderr, "--config FILE or --check-config FILE is required (--help for more)\n");
    return robostral::kExitUsage;
  }
  if (safe_stop) return robostral::run_safe_stop(options.config_path);
  return robostral::run_navd(options);
}
