#include "daemon/config/dds_security_section.hpp"
#include "daemon/config/sections.hpp"

namespace robostral::config {

void read_dds(ConfigNode& node, DdsConfig& out) {
  node.read("enabled", out.enabled);
  node.read("domain_id", out.domain_id, -1, 232);
  node.read("interface", out.interface);
  node.read("peers", out.peers);
  node.read("multicast", out.multicast);
  if (!out.multicast && out.peers.empty()) {
    node.fail("multicast", "without multicast DDS needs `peers` to discover anyone (127.0.0.1 on loopback)");
  }
  const bool secure = node.has("security");
  ConfigNode security = node.child("security");
  if (secure) read_dds_security(security, out.security);
  security.finish();
  // Cyclone's access control parses governance and permissions domain ids up to 230 only.
  if (secure && out.domain_id > 230)
    node.fail("domain_id", "with dds.security the domain id must be at most 230");
}

}  // namespace robostral::config
