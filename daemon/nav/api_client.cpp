#include "daemon/nav/api_client.hpp"

#include <chrono>
#include <optional>
#include <thread>

#include "daemon/api/api_topics.hpp"
#include "daemon/api/ros_api_messages.hpp"
#include "daemon/config/dds_security_section.hpp"
#include "drivers/dds/cyclone_xml.hpp"
#include "drivers/dds/ros_conversions.hpp"

namespace robostral::nav {
namespace {

void pause() {
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

}  // namespace

Result<std::unique_ptr<ApiClient>> ApiClient::open(const ApiClientOptions& options) {
  DdsConfig config;
  if (options.loopback) config = dds::loopback_config(options.domain);
  config.domain_id = options.domain;
  if (!options.interface.empty()) config.interface = options.interface;
  if (!options.peers.empty()) {
    config.peers = options.peers;
    config.multicast = false;
  }
  if (!options.security_file.empty()) {
    Result<DdsSecurityConfig> security = load_dds_security(options.security_file);
    if (!security) return Status(security.status().code(), "--security: " + security.status().message());
    config.security = std::move(security).value();
  }
  Result<std::unique_ptr<dds::Participant>> participant = dds::Participant::open(config);
  if (!participant) return Status(participant.status().code(), "DDS: " + participant.status().message());
  std::unique_ptr<ApiClient> client(new ApiClient());
  client->participant_ = std::move(participant).value();
  client->timeout_ = seconds(options.timeout_s);
  client->security_ = config.security.enabled();
  client->ros_namespace_ = options.ros_namespace;
  dds::Participant& p = *client->participant_;
  using dds::QosProfile;
  const auto ns = [&options](std::string_view topic) {
    return api::namespaced(options.ros_namespace, topic);
  };
  auto instruction =
      dds::Writer<dds::msg::String>::create(p, ns(api::kInstructionTopic), QosProfile::kRosDefault);
  auto cancel = dds::Writer<dds::msg::Empty>::create(p, ns(api::kCancelTopic), QosProfile::kRosDefault);
  auto estop = dds::Writer<dds::msg::Bool>::create(p, ns(api::kEstopTopic), QosProfile::kRosDefault);
  auto release =
      dds::Writer<dds::msg::Empty>::create(p, ns(api::kEstopReleaseTopic), QosProfile::kRosDefault);
  auto teleop = dds::Writer<dds::msg::Twist>::create(p, ns(api::kTeleopTopic), QosProfile::kRosDefault);
  auto status = dds::Reader<dds::msg::String>::create(p, ns(api::kStatusTopic), QosProfile::kRosDefault);
  auto diagnostics =
      dds::Reader<dds::msg::DiagnosticArray>::create(p, ns(api::kDiagnosticsTopic), QosProfile::kRosDefault);
  for (const Status& s : {instruction.status(), cancel.status(), estop.status(), release.status(),
                          teleop.status(), status.status(), diagnostics.status()}) {
    if (!s) return Status(s.code(), "DDS: " + s.message());
  }
  client->instruction_ = std::move(instruction).value();
  client->cancel_ = std::move(cancel).value();
  client->estop_ = std::move(estop).value();
  client->release_ = std::move(release).value();
  client->teleop_ = std::move(teleop).value();
  client->status_ = std::move(status).value();
  client->diagnostics_ = std::move(diagnostics).value();
  return client;
}

std::string ApiClient::no_daemon(const std::string& topic, const std::string& what) const {
  return "no robostral-navd answered on DDS domain " + std::to_string(domain()) + ": " + what + " on " +
         topic + " within " + std::to_string(static_cast<int>(to_seconds(timeout_))) +
         " s (is the daemon running with dds.enabled on this domain, and can DDS reach it: --domain, "
         "--loopback, --interface, --peer? Is --namespace its api.namespace" +
         (ros_namespace_.empty() ? std::string(" (none given)") : " (" + ros_namespace_ + ")") + "?" +
         (security_ ? " With DDS Security: are this --security certificate and the daemon's signed by the "
                      "same CA, and do the permissions allow this topic?)"
                    : " A daemon with dds.security answers only to --security with a valid certificate.)");
}

template <typename T>
Status ApiClient::send(dds::Writer<T>& writer, const T& sample) {
  const Timestamp give_up = monotonic_now() + timeout_;
  while (writer.matched_readers() == 0) {
    if (monotonic_now() > give_up)
      return Status(StatusCode::kUnavailable, no_daemon(writer.topic(), "no reader"));
    pause();
  }
  if (Status s = writer.write(sample); !s) return s;
  // Reliable: wait until the daemon has the sample, so exiting right after cannot lose it.
  if (dds_wait_for_acks(writer.handle(), static_cast<dds_duration_t>(timeout_)) < 0) {
    return Status(StatusCode::kTimeout, no_daemon(writer.topic(), "no acknowledgement"));
  }
  return Status::ok();
}

Status ApiClient::instruct(const std::string& text) {
  dds::msg::String sample{};
  sample.data = const_cast<char*>(text.c_str());
  return send(instruction_, sample);
}

Status ApiClient::cancel() {
  return send(cancel_, dds::msg::Empty{});
}

Status ApiClient::estop() {
  dds::msg::Bool sample{};
  sample.data = true;
  return send(estop_, sample);
}

Status ApiClient::release() {
  return send(release_, dds::msg::Empty{});
}

Status ApiClient::teleop(const Twist2& twist) {
  const dds::msg::Twist sample = dds::to_ros_twist(twist);
  if (!teleop_matched_) {
    Status s = send(teleop_, sample);
    teleop_matched_ = s.is_ok();
    return s;
  }
  return teleop_.write(sample);
}

Result<nlohmann::json> ApiClient::next_status(Duration timeout) {
  const Timestamp give_up = monotonic_now() + timeout;
  for (;;) {
    std::string newest;
    bool got = false;
    status_.take([&](const dds::msg::String& sample, const dds_sample_info_t&) {
      newest = sample.data != nullptr ? sample.data : "";
      got = true;
    });
    if (got) {
      nlohmann::json parsed = nlohmann::json::parse(newest, nullptr, false);
      if (parsed.is_discarded() || !parsed.is_object()) {
        return Status(StatusCode::kParseError, "the status on " + status_.topic() + " is not JSON");
      }
      return parsed;
    }
    if (monotonic_now() > give_up) {
      return Status(StatusCode::kTimeout, no_daemon(status_.topic(), "no status"));
    }
    pause();
  }
}

Result<api::DiagnosticsReport> ApiClient::next_diagnostics(Duration timeout) {
  const Timestamp give_up = monotonic_now() + timeout;
  for (;;) {
    std::optional<api::DiagnosticsReport> newest;
    diagnostics_.take([&](const dds::msg::DiagnosticArray& sample, const dds_sample_info_t&) {
      newest = api::from_message(sample);
    });
    if (newest) return *newest;
    if (monotonic_now() > give_up) {
      return Status(StatusCode::kTimeout, no_daemon(diagnostics_.topic(), "no diagnostics"));
    }
    pause();
  }
}

}  // namespace robostral::nav
