// Cyclone DDS Security: the <Security> element of the domain's configuration (the builtin
// authentication, access-control and cryptography plugins with the participant's files) and where
// the plugins are. Debian installs them outside the library path, so they are named by absolute path.
#pragma once

#include <string>

#include "core/status.hpp"
#include "drivers/dds/dds_config.hpp"

namespace robostral::dds {

// The folder of libdds_security_{auth,ac,crypto}.so: config.plugin_dir, else the one this build
// found next to Cyclone (empty when it found none).
std::string security_plugin_dir(const DdsSecurityConfig& config);

// Ok when the three plugins are in security_plugin_dir(config), else what is missing and what to set.
Status check_security_plugins(const DdsSecurityConfig& config);

// <Security>...</Security> with file: URIs for the certificates, key and signed documents.
std::string security_xml(const DdsSecurityConfig& config);

}  // namespace robostral::dds
