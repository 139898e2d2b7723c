#include "drivers/dds/cyclone_xml.hpp"

#include <cstdlib>
#include <string_view>

#include "drivers/dds/cyclone_security.hpp"

namespace robostral::dds {
namespace {

constexpr int kMaxDomainId = 232;  // the largest id whose RTPS ports stay below 65536

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

int resolve_domain_id(int configured) {
  if (configured >= 0) return configured <= kMaxDomainId ? configured : -1;
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long value = std::strtol(env, &end, 10);
  if (*end != '\0' || value < 0 || value > kMaxDomainId) return -1;
  return static_cast<int>(value);
}

std::string cyclone_xml(const DdsConfig& config) {
  std::string xml = "<CycloneDDS><Domain id=\"any\"><General>";
  if (!config.interface.empty()) {
    xml += "<Interfaces><NetworkInterface name=\"" + xml_escape(config.interface) + "\"/></Interfaces>";
  }
  if (!config.multicast) xml += "<AllowMulticast>false</AllowMulticast>";
  xml += "</General>";
  if (!config.peers.empty()) {
    xml += "<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers>";
    for (const std::string& peer : config.peers) xml += "<Peer address=\"" + xml_escape(peer) + "\"/>";
    xml += "</Peers></Discovery>";
  }
  if (config.security.enabled()) xml += security_xml(config.security);
  xml += "</Domain></CycloneDDS>";
  return xml;
}

DdsConfig loopback_config(int domain_id) {
  DdsConfig config;
  config.domain_id = domain_id;
  config.interface = "lo";
  config.multicast = false;
  config.peers = {"127.0.0.1"};
  return config;
}

}  // namespace robostral::dds
