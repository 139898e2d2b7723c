#include "daemon/nav/api_commands.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "daemon/api/api_topics.hpp"

namespace robostral::nav {
namespace {

using nlohmann::json;

int fail(const std::string& message) {
  std::cerr << "robostral-nav: " << message << "\n";
  return 1;
}

void add_dds_options(CLI::App* cmd, ApiClientOptions& o) {
  cmd->add_option("--domain", o.domain, "DDS domain id (default: ROS_DOMAIN_ID, else 0)");
  cmd->add_flag("--loopback", o.loopback, "DDS on loopback only (interface lo, unicast peer 127.0.0.1)");
  cmd->add_option("--interface", o.interface, "Network interface for DDS (as dds.interface)");
  cmd->add_option("--peer", o.peers, "Unicast discovery peer (repeatable; turns multicast off)");
  cmd->add_option("--timeout", o.timeout_s, "Seconds to wait for the daemon (default 3)");
  // A bad namespace is a usage error (exit 2); a good one is normalised to "/robot1" here.
  const CLI::Validator ros_namespace(
      [](std::string& text) {
        const std::optional<std::string> normalised = api::normalise_namespace(text);
        if (!normalised) return "not a ROS 2 namespace like robot1 or /fleet/robot1: '" + text + "'";
        text = *normalised;
        return std::string();
      },
      "NAMESPACE");
  cmd->add_option("--namespace", o.ros_namespace,
                  "The daemon's api.namespace (robot1: its topics are /robot1/robostral/status, ...)")
      ->transform(ros_namespace);
  cmd->add_option("--security", o.security_file,
                  "DDS Security: a YAML file with the keys of dds.security (scripts/dds-security-certs "
                  "writes one per participant)")
      ->check(CLI::ExistingFile);
}

std::string text_of(const json& status, const char* key) {
  const auto it = status.find(key);
  return it != status.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::uint64_t count_of(const json& status, const char* group, const char* key) {
  const auto g = status.find(group);
  if (g == status.end() || !g->is_object()) return 0;
  const auto it = g->find(key);
  return it != g->end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : 0;
}

std::uint64_t instruction_n(const json& status) {
  const auto it = status.find("last_instruction");
  if (it == status.end() || !it->is_object()) return 0;
  return it->value("n", std::uint64_t{0});
}

std::string describe(const json& status) {
  return text_of(status, "state") + " (" + text_of(status, "reason") + ")";
}

// Waits for a status in which `counter` has gone past `before` and `done` holds; returns it, or the
// newest status seen when the timeout passed first (then `reached` is false).
template <typename Done>
Result<json> await_status(ApiClient& client, const char* counter, std::uint64_t before, Done done,
                          bool& reached) {
  const Timestamp give_up = monotonic_now() + client.timeout();
  json newest;
  reached = false;
  while (monotonic_now() < give_up) {
    Result<json> status = client.next_status(give_up - monotonic_now());
    if (!status) break;
    newest = std::move(status).value();
    if (count_of(newest, "commands", counter) > before && done(newest)) {
      reached = true;
      return newest;
    }
  }
  if (newest.is_null()) return Status(StatusCode::kTimeout, "no status after the command");
  return newest;
}

int run_instruct(ApiClient& client, const ApiCommandOptions& o) {
  Result<json> first = client.next_status(client.timeout());
  if (!first) return fail(first.status().message());
  const std::uint64_t before = instruction_n(*first);
  if (Status s = client.instruct(o.text); !s) return fail(s.message());
  // The daemon's answer: the status whose last_instruction is ours.
  json answer;
  const Timestamp give_up = monotonic_now() + client.timeout();
  while (answer.is_null()) {
    if (monotonic_now() > give_up) return fail("the daemon did not report the instruction in its status");
    Result<json> status = client.next_status(give_up - monotonic_now());
    if (status && instruction_n(*status) > before) answer = std::move(status).value();
  }
  const json& last = answer["last_instruction"];
  if (!last.value("accepted", false)) {
    const std::string reason = last.value("reason", std::string("(no reason given)"));
    return fail(reason.rfind("instruction refused", 0) == 0 ? reason : "instruction refused: " + reason);
  }
  std::cout << "instruction accepted: " << describe(answer) << std::endl;
  if (!o.wait) return 0;
  const bool forever = o.wait_limit_s <= 0.0;
  const Timestamp wait_until = monotonic_now() + seconds(o.wait_limit_s);
  Timestamp last_heard = monotonic_now();
  // A daemon may take a moment to start navigating after accepting (the simulator first moves the
  // robot to the episode's start): until it has, an idle state is not yet the episode's end.
  bool started = text_of(answer, "state") == "navigating";
  const Timestamp start_limit = monotonic_now() + client.timeout();
  for (;;) {
    Result<json> status = client.next_status(seconds(1.0));
    if (status) {
      last_heard = monotonic_now();
      const std::string state = text_of(*status, "state");
      started = started || state == "navigating";
      const bool not_yet =
          !started && (state == "idle" || state == "active") && monotonic_now() < start_limit;
      if (state != "navigating" && !not_yet) {
        std::cout << "episode ended: " << describe(*status) << std::endl;
        return state == "idle" || state == "active" ? 0 : 1;
      }
    } else if (monotonic_now() - last_heard > client.timeout()) {
      return fail("lost the daemon's status while waiting: " + status.status().message());
    }
    if (!forever && monotonic_now() > wait_until) return fail("the episode did not end within --wait-limit");
  }
}

// cancel, estop: send, then wait until the status shows the effect.
template <typename Send, typename Done>
int run_simple(ApiClient& client, const char* counter, const char* what, Send send, Done done) {
  Result<json> first = client.next_status(client.timeout());
  if (!first) return fail(first.status().message());
  const std::uint64_t before = count_of(*first, "commands", counter);
  if (Status s = send(); !s) return fail(s.message());
  bool reached = false;
  Result<json> after = await_status(client, counter, before, done, reached);
  if (!after) return fail(std::string(what) + " sent, but " + after.status().message());
  if (!reached) return fail(std::string(what) + " sent, but the daemon is " + describe(*after));
  std::cout << what << ": " << describe(*after) << std::endl;
  return 0;
}

bool latched_state(const std::string& state) {
  return state == "estop" || state == "fault";
}

// release: one latch per call, the fault first, then an e-stop engaged before or during it. Waits
// until the state has left the latch it found; says so when another one is still held.
int run_release(ApiClient& client) {
  Result<json> first = client.next_status(client.timeout());
  if (!first) return fail(first.status().message());
  const std::string held = text_of(*first, "state");
  const std::uint64_t before = count_of(*first, "commands", "release");
  if (Status s = client.release(); !s) return fail(s.message());
  const auto left_latch = [&](const json& s) { return !latched_state(held) || text_of(s, "state") != held; };
  bool reached = false;
  Result<json> after = await_status(client, "release", before, left_latch, reached);
  if (!after) return fail("release sent, but " + after.status().message());
  if (!reached) return fail("release sent, but the daemon is still " + describe(*after));
  const std::string state = text_of(*after, "state");
  if (!latched_state(held)) {
    std::cout << "nothing to release: " << describe(*after) << std::endl;
  } else if (latched_state(state)) {
    std::cout << (held == "fault" ? "fault" : "e-stop") << " released, still latched: " << describe(*after)
              << "; run release again to clear it" << std::endl;
  } else {
    std::cout << (held == "fault" ? "fault" : "e-stop") << " released: " << describe(*after) << std::endl;
  }
  return 0;
}

int run_teleop(ApiClient& client, const ApiCommandOptions& o) {
  const Twist2 twist{o.vx, o.vy, o.wz};
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / o.rate_hz));
  const auto end = std::chrono::steady_clock::now() + std::chrono::nanoseconds(seconds(o.for_s));
  auto next = std::chrono::steady_clock::now();
  int sent = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (Status s = client.teleop(twist); !s) return fail(s.message());
    ++sent;
    next += period;
    std::this_thread::sleep_until(next);
  }
  std::cout << "teleop: sent " << sent << " commands (vx " << o.vx << ", vy " << o.vy << ", wz " << o.wz
            << ") over " << o.for_s << " s; the daemon releases teleop after its timeout" << std::endl;
  return 0;
}

const char* level_name(std::uint8_t level) {
  switch (level) {
    case 0: return "OK";
    case 1: return "WARN";
    case 2: return "ERROR";
    default: return "STALE";
  }
}

void print_diagnostics(const api::DiagnosticsReport& report) {
  std::string hardware;
  for (const auto& s : report.status) {
    if (!s.hardware_id.empty()) hardware = s.hardware_id;
  }
  std::cout << "robostral top: " << (hardware.empty() ? "robot" : hardware) << "\n";
  for (const auto& s : report.status) {
    std::cout << "\n[" << level_name(s.level) << "] " << s.name << (s.message.empty() ? "" : ": " + s.message)
              << "\n";
    for (const auto& kv : s.values) {
      char line[128];
      std::snprintf(line, sizeof line, "  %-22s %s\n", kv.key.c_str(), kv.value.c_str());
      std::cout << line;
    }
  }
  std::cout << std::flush;
}

int run_top(ApiClient& client, const ApiCommandOptions& o) {
  const bool tty = isatty(STDOUT_FILENO) != 0;
  for (;;) {
    Result<api::DiagnosticsReport> report = client.next_diagnostics(client.timeout());
    if (!report) return fail(report.status().message());
    if (tty && !o.once) std::cout << "\x1b[H\x1b[2J";
    print_diagnostics(*report);
    if (o.once) return 0;
  }
}

}  // namespace

void add_api_commands(CLI::App& app, ApiCommandOptions& o) {
  o.instruct = app.add_subcommand("instruct", "Start a navigation episode on the running daemon");
  o.instruct->add_option("text", o.text, "The instruction")->required();
  o.instruct->add_flag("--wait", o.wait, "Block until the episode ends and print why it ended");
  o.instruct->add_option("--wait-limit", o.wait_limit_s, "With --wait: give up after this many seconds");
  o.cancel = app.add_subcommand("cancel", "End the current episode; the robot comes to rest");
  o.estop = app.add_subcommand("estop", "Engage the e-stop: zero command, latched until release");
  o.release = app.add_subcommand(
      "release", "Release the e-stop or a fault (one per call: a fault first, then an e-stop held with it)");
  o.teleop = app.add_subcommand("teleop", "Drive manually (body twist) for a while");
  o.teleop->add_option("vx", o.vx, "Forward speed, m/s")->required();
  o.teleop->add_option("vy", o.vy, "Left speed, m/s")->required();
  o.teleop->add_option("wz", o.wz, "Yaw rate, rad/s (counter-clockwise)")->required();
  o.teleop->add_option("--for", o.for_s, "Seconds to keep driving (default 1)")
      ->check(CLI::Range(0.0, 3600.0));
  o.teleop->add_option("--rate", o.rate_hz, "Messages per second (default 20)")
      ->check(CLI::Range(10.0, 20.0));
  o.status = app.add_subcommand("status", "Print the daemon's status (JSON)");
  o.top = app.add_subcommand("top", "Live per-thread rates, latency percentiles, drops and faults");
  o.top->add_flag("--once", o.once, "Print one report and exit");
  for (CLI::App* cmd : {o.instruct, o.cancel, o.estop, o.release, o.teleop, o.status, o.top}) {
    add_dds_options(cmd, o.client);
  }
}

int run_api_command(const ApiCommandOptions& o) {
  const bool any = o.instruct->parsed() || o.cancel->parsed() || o.estop->parsed() || o.release->parsed() ||
                   o.teleop->parsed() || o.status->parsed() || o.top->parsed();
  if (!any) return -1;
  Result<std::unique_ptr<ApiClient>> opened = ApiClient::open(o.client);
  if (!opened) return fail(opened.status().message());
  ApiClient& client = **opened;
  if (o.instruct->parsed()) return run_instruct(client, o);
  if (o.cancel->parsed()) {
    return run_simple(
        client, "cancel", "cancelled", [&] { return client.cancel(); },
        [](const json& s) { return text_of(s, "state") != "navigating"; });
  }
  if (o.estop->parsed()) {
    return run_simple(
        client, "estop", "e-stop engaged", [&] { return client.estop(); },
        [](const json& s) { return text_of(s, "state") == "estop"; });
  }
  if (o.release->parsed()) return run_release(client);
  if (o.teleop->parsed()) return run_teleop(client, o);
  if (o.status->parsed()) {
    Result<json> status = client.next_status(client.timeout());
    if (!status) return fail(status.status().message());
    std::cout << status->dump(2, ' ', false, json::error_handler_t::replace) << std::endl;
    return 0;
  }
  return run_top(client, o);
}

}  // namespace robostral::nav
