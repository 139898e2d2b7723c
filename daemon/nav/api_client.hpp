// ApiClient: robostral-nav's side of the daemon's DDS API. It joins the daemon's domain, sends the
// commands (waiting for the daemon's reader first, and for its acknowledgement after, so a one-shot
// message is neither sent into the void nor lost when the process exits) and reads the status and
// diagnostics. Every error names the domain and the topic and says what to check. With a namespace
// (--namespace robot1) it talks to the daemon whose api.namespace it is, and to no other.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/se2.hpp"
#include "core/status.hpp"
#include "core/time.hpp"
#include "daemon/api/diagnostics.hpp"
#include "drivers/dds/dds_endpoint.hpp"

namespace robostral::nav {

struct ApiClientOptions {
  int domain = -1;        // -1: ROS_DOMAIN_ID, else 0
  bool loopback = false;  // interface lo, no multicast, peer 127.0.0.1 (as the daemon's loopback config)
  std::string interface;  // like dds.interface
  std::vector<std::string> peers;  // like dds.peers (turns multicast off)
  std::string security_file;       // DDS Security: a YAML file with the keys of dds.security
  std::string ros_namespace;       // the daemon's api.namespace, normalised ("/robot1"); "" for none
  double timeout_s = 3.0;          // how long to wait for the daemon
};

class ApiClient {
 public:
  static Result<std::unique_ptr<ApiClient>> open(const ApiClientOptions& options);

  Status instruct(const std::string& text);
  Status cancel();
  Status estop();    // true on /robostral/estop
  Status release();  // /robostral/estop_release: one latch (a fault, then an e-stop)
  // One teleop message (after the first call has found the daemon's reader).
  Status teleop(const Twist2& twist);

  // The next /robostral/status (parsed) or /diagnostics sample within `timeout`.
  Result<nlohmann::json> next_status(Duration timeout);
  Result<api::DiagnosticsReport> next_diagnostics(Duration timeout);

  int domain() const { return participant_->domain_id(); }
  // For more topics on the same domain (one Participant per domain per process), e.g. the soak's faults.
  dds::Participant& participant() { return *participant_; }
  Duration timeout() const { return timeout_; }

 private:
  ApiClient() = default;
  template <typename T>
  Status send(dds::Writer<T>& writer, const T& sample);
  std::string no_daemon(const std::string& topic, const std::string& what) const;

  std::unique_ptr<dds::Participant> participant_;
  Duration timeout_ = 0;
  std::string ros_namespace_;
  bool security_ = false;  // DDS Security on: a silent daemon may be one that refused our certificate
  dds::Writer<dds::msg::String> instruction_;
  dds::Writer<dds::msg::Empty> cancel_;
  dds::Writer<dds::msg::Bool> estop_;
  dds::Writer<dds::msg::Empty> release_;
  dds::Writer<dds::msg::Twist> teleop_;
  dds::Reader<dds::msg::String> status_;
  dds::Reader<dds::msg::DiagnosticArray> diagnostics_;
  bool teleop_matched_ = false;
};

}  // namespace robostral::nav
