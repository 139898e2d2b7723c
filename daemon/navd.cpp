#include "daemon/navd.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "daemon/config/daemon_config.hpp"
#include "daemon/io/daemon_io.hpp"
#include "daemon/io/make_io_parts.hpp"
#include "daemon/runtime/camera_info_at_start.hpp"
#include "daemon/runtime/dds_context.hpp"
#include "daemon/runtime/make_platform.hpp"
#include "daemon/runtime/make_runtime_policy.hpp"
#include "daemon/runtime/runtime.hpp"
#include "daemon/runtime/runtime_threads.hpp"
#include "daemon/service/shutdown_signals.hpp"
#include "daemon/service/systemd_notifier.hpp"
#include "daemon/simulation/simulation_mode.hpp"
#include "drivers/camera/make_camera.hpp"
#include "planner/vlm_client.hpp"
#include "rt/realtime_setup.hpp"

namespace robostral {
namespace {

constexpr int kExitStartFailed = 1;
constexpr int kExitConfigError = 2;

// DDS when the API, a DDS-driven platform or a ROS 2 camera needs it; else none.
Result<DdsContext> open_dds_if_needed(const DaemonConfig& config) {
  if (!config.dds.enabled && !platform_uses_dds(config.platform) && config.camera.source != "ros2") {
    return DdsContext{};
  }
  return open_dds(config.dds);
}

Result<RuntimeParts> make_parts(const DaemonConfig& config, DdsContext& dds, const Clock& clock,
                                SimulationMode* world) {
  RuntimeParts parts;
  if (world != nullptr) {
    parts.platform = world->take_platform();
    parts.camera = world->take_camera();
  } else {
    Result<std::unique_ptr<Platform>> platform =
        make_platform(config.platform, dds.participant.get(), dds.loop.get());
    if (!platform) return platform.status();
    parts.platform = std::move(platform).value();
  }
  if (world == nullptr && config.camera.source != "sim") {
    Result<std::unique_ptr<Camera>> camera =
        make_camera(config.camera, dds.participant.get(), dds.loop.get());
    if (!camera) return camera.status();
    parts.camera = std::move(camera).value();
  }
  Result<std::unique_ptr<planner::VlmClient>> client = planner::VlmClient::create(config.planner);
  if (!client) return client.status();
  parts.transport = std::move(client).value();
  Result<std::unique_ptr<Policy>> policy = make_runtime_policy(config, parts.platform->capabilities(), clock);
  if (!policy) return policy.status();
  parts.policy = std::move(policy).value();
  // In simulation the policy can be made to fail on purpose (the fault tests).
  if (world != nullptr) parts.policy = world->wrap_policy(std::move(parts.policy));
  return parts;
}

// systemd allows TimeoutStopSec (5 s) for all of it. The control thread ends within a tick or two
// (its stop waits at most 0.5 s for a configure() in flight on the reconnect thread); the others may
// sit in a camera read or a policy call, and are left behind rather than waited for.
constexpr Duration kControlStopLimit = millis(1000);
constexpr Duration kOtherThreadsStopLimit = millis(1000);

// Leaves at once, without the destructors of objects that a thread left running may still use.
[[noreturn]] void leave_now(int code) {
  spdlog::default_logger()->flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

// The motors first: the control thread's last act is a zero command and the platform's deactivate,
// before any other thread is waited for; then the DDS io loop's last step puts a DDS robot's stop on
// the wire; then the rest.
int shut_down(Runtime& runtime, RuntimeThreads& threads, DaemonIo& io, DdsContext& dds) {
  const bool control_ended = threads.stop_control(kControlStopLimit);
  if (!control_ended)
    spdlog::error("stop: the control thread did not end within 1 s: motors not deactivated");
  if (dds.loop) dds.loop->stop();
  io.stop(monotonic_now());
  const std::vector<std::string> left = threads.stop_others(kOtherThreadsStopLimit);
  for (const std::string& name : left)
    spdlog::warn("stop: the {} thread did not end within 1 s: left running", name);
  if (!control_ended) leave_now(kExitStartFailed);
  const Twist2 last = runtime.control().last_command();
  const Pose2 pose = runtime.snapshot().pose;
  const Status stopped = threads.control_stop_status();
  if (stopped) {
    spdlog::info(
        "stopped: motors zeroed and disabled; last command vx={:.3f} vy={:.3f} wz={:.3f}; odometry x={:.3f} "
        "y={:.3f} theta={:.3f}",
        last.vx, last.vy, last.wz, pose.x, pose.y, pose.theta);
  } else {
    spdlog::error("stop: {}", stopped.message());
  }
  const int code = stopped ? 0 : kExitStartFailed;
  if (!left.empty()) leave_now(code);
  (void)runtime.stop(monotonic_now());  // the lifecycle's last transitions; the motors are off already
  return code;
}

// A start-up that failed before the control thread ran: nothing to stop but the objects in scope.
int start_failed(const std::string& message) {
  spdlog::error("{}", message);
  return kExitStartFailed;
}

// A start-up that failed once the control thread ran: its threads and the runtime are stopped (the
// motors zeroed and disabled) before the daemon exits.
int abandon_start(RuntimeThreads& threads, Runtime& runtime, const std::string& message) {
  spdlog::error("{}", message);
  threads.stop();
  (void)runtime.stop(monotonic_now());
  return kExitStartFailed;
}

// In simulation the world comes first: it starts the expert VLM and points the planner (in `config`)
// at it. Null when the simulation is off.
Result<std::unique_ptr<SimulationMode>> open_simulation(DaemonConfig& config, const Clock& clock) {
  if (!config.simulation.enabled) return std::unique_ptr<SimulationMode>();
  return make_simulation_mode(config, clock);
}

// The lifecycle's transitions, in the journal and in systemd's status line.
Lifecycle::Observer report_transitions(SystemdNotifier& notifier) {
  return [&notifier](LifecycleState from, LifecycleState to, const std::string& reason) {
    spdlog::info("state: {} -> {} ({})", to_string(from), to_string(to), reason);
    notifier.status(std::string(to_string(to)) + ": " + reason);
  };
}

// The DDS io loop (when there is one) runs before the runtime starts: a DDS robot's platform, which
// the runtime configures and activates, talks through that loop (platforms/dds_common).
Status start_dds_and_runtime(DdsContext& dds, Runtime& runtime,
                             const std::function<void()>& io_thread_setup) {
  if (dds.loop) {
    if (Status s = dds.loop->start(io_thread_setup); !s)
      return Status(s.code(), "DDS io loop: " + s.message());
  }
  return runtime.start(monotonic_now());
}

// The main thread only waits for a signal (or, with --exit-when-idle, the end of the episode).
void wait_for_stop(ShutdownSignals& signals, const DaemonIo& io, bool exit_when_idle) {
  int signal = 0;
  while ((signal = signals.poll()) == 0) {
    if (exit_when_idle && io.episodes_finished() > 0) {
      spdlog::info("episode finished: exiting as asked (--exit-when-idle)");
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  spdlog::info("{} received: stopping the robot", signal == SIGTERM ? "SIGTERM" : "SIGINT");
}

}  // namespace

int run_navd(const NavdOptions& options) {
  Result<DaemonConfig> config = load_config(options.config_path);
  if (!config) {
    spdlog::error("{}", config.status().message());
    return kExitConfigError;
  }
  // Before any thread starts, so that every thread inherits the blocked signals.
  Result<ShutdownSignals> signals = ShutdownSignals::block();
  if (!signals) return start_failed(signals.status().message());
  SystemdNotifier notifier;

  Result<DdsContext> dds = open_dds_if_needed(*config);
  if (!dds) return start_failed("DDS: " + dds.status().message());
  // Before anything is built from the configuration: the policy keeps a pointer to its geometry.
  if (dds->participant) take_intrinsics_from_camera_info(config->camera, *dds->participant);
  MonotonicClock clock;
  Result<std::unique_ptr<SimulationMode>> world = open_simulation(*config, clock);
  if (!world) return start_failed(world.status().message());
  Result<RuntimeParts> parts = make_parts(*config, *dds, clock, world->get());
  if (!parts) return start_failed(parts.status().message());
  Runtime runtime(*config, std::move(parts).value(), clock, report_transitions(notifier));
  // The io thread (the DDS io loop's, or DaemonIo's own without DDS) gets rt.threads.io.
  const std::function<void()> io_thread_setup = [io_settings = config->rt.io] {
    if (const rt::RealtimeReport report = rt::apply_thread_settings(io_settings); !report.ok) {
      spdlog::warn("{}", report.warning);
    }
  };
  if (Status s = start_dds_and_runtime(*dds, runtime, io_thread_setup); !s) return start_failed(s.message());
  RuntimeThreads threads(runtime);
  for (const std::string& warning : threads.start(config->rt)) spdlog::warn("{}", warning);

  Result<IoParts> io_parts = make_io_parts(*config, runtime, dds->participant.get(), world->get());
  if (!io_parts) return abandon_start(threads, runtime, io_parts.status().message());
  const InstructionSink instruct = io_parts->instruct;
  DaemonIo io(runtime, notifier, std::move(io_parts->parts),
              static_cast<Duration>(1e9 / config->rt.io.rate_hz));
  if (!options.instruction.empty()) {
    if (Status s = instruct(options.instruction); !s) spdlog::error("{}", s.message());
  }
  if (Status s = io.start(dds->loop.get(), io_thread_setup); !s) {
    return abandon_start(threads, runtime, "io thread: " + s.message());
  }
  notifier.ready();
  spdlog::info("robostral-navd ready: platform {} ({}), VLM {}", config->platform.name, config->platform.type,
               config->planner.url);

  wait_for_stop(*signals, io, options.exit_when_idle);
  notifier.stopping();
  return shut_down(runtime, threads, io, *dds);
}

}  // namespace robostral
