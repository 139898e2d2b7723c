// The Cyclone DDS configuration XML built from DdsConfig, handed to dds_create_domain so that the
// daemon never depends on CYCLONEDDS_URI or a file next to it.
#pragma once

#include <string>
#include <string_view>

#include "drivers/dds/dds_config.hpp"

namespace robostral::dds {

// The domain id the configuration selects: `configured` when >= 0, else ROS_DOMAIN_ID from the
// environment (a number in 0..232), else 0. An unusable ROS_DOMAIN_ID yields -1.
int resolve_domain_id(int configured);

// <CycloneDDS><Domain>...</Domain></CycloneDDS> for the interface, multicast, peer and security
// settings. Text that could break the XML (quotes, angle brackets) is escaped.
std::string cyclone_xml(const DdsConfig& config);

// A configuration for tests and benchmarks on loopback: interface lo, no multicast, peer 127.0.0.1.
DdsConfig loopback_config(int domain_id);

// `text` with & < > " ' replaced by their XML entities.
std::string xml_escape(std::string_view text);

}  // namespace robostral::dds
