// The `dds` section: the daemon's DDS participant (one per domain), how it finds its peers and,
// optionally, the DDS Security files it authenticates and encrypts with.
#pragma once

#include <string>
#include <vector>

namespace robostral {

// Cyclone DDS Security (DDS Security 1.1 builtin plugins: PKI authentication, signed permissions,
// AES-GCM): on when identity_certificate is set. Paths are absolute (the config reader makes them so).
struct DdsSecurityConfig {
  std::string identity_ca;           // PEM certificate of the CA that signs the participants' certificates
  std::string identity_certificate;  // this participant's certificate (PEM), signed by identity_ca
  std::string private_key;           // its private key (PEM)
  std::string password;              // the private key's password when it is encrypted (never logged)
  std::string permissions_ca;        // PEM certificate of the CA that signed governance and permissions
  std::string governance;            // the domain's signed governance document (S/MIME, .p7s)
  std::string permissions;           // this participant's signed permissions document (S/MIME, .p7s)
  std::string plugin_dir;  // holds libdds_security_{auth,ac,crypto}.so; empty: where this build found them

  bool enabled() const { return !identity_certificate.empty(); }
};

struct DdsConfig {
  bool enabled = true;
  int domain_id = -1;     // -1 takes ROS_DOMAIN_ID from the environment, else 0
  std::string interface;  // network interface to restrict DDS to; empty lets Cyclone choose
  // Unicast discovery peers (addresses or host names). Non-empty peers also select
  // ParticipantIndex "auto", without which unicast discovery cannot find several processes.
  std::vector<std::string> peers;
  bool multicast = true;       // false: discovery only through `peers` (loopback, networks without multicast)
  DdsSecurityConfig security;  // off by default: plain DDS
};

}  // namespace robostral
