// The `dds.security` sub-section (Cyclone DDS Security files), read in the daemon's configuration and,
// on its own, from the file of `robostral-nav --security`. Every file is checked when the
// configuration is loaded, so a missing or wrong file stops the daemon before it starts.
#pragma once

#include <string>

#include "core/status.hpp"
#include "daemon/config/config_node.hpp"
#include "drivers/dds/dds_config.hpp"

namespace robostral::config {

// Reads the keys of a security mapping (identity_ca, identity_certificate, private_key,
// permissions_ca, governance, permissions, password_file, plugin_dir) into out.
void read_dds_security(ConfigNode& node, DdsSecurityConfig& out);

}  // namespace robostral::config

namespace robostral {

// A YAML file holding just that mapping (what scripts/dds-security-certs writes as security.yaml).
Result<DdsSecurityConfig> load_dds_security(const std::string& path);

}  // namespace robostral
