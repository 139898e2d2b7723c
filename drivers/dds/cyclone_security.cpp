#include "drivers/dds/cyclone_security.hpp"

#include <unistd.h>

#include <array>

#include "drivers/dds/cyclone_xml.hpp"

namespace robostral::dds {
namespace {

struct Plugin {
  const char* element;  // Authentication, AccessControl, Cryptographic
  const char* library;  // file name in the plugin folder
  const char* init;     // the plugin's entry points
  const char* finalize;
};

constexpr std::array<Plugin, 3> kPlugins{{
    {"Authentication", "libdds_security_auth.so", "init_authentication", "finalize_authentication"},
    {"AccessControl", "libdds_security_ac.so", "init_access_control", "finalize_access_control"},
    {"Cryptographic", "libdds_security_crypto.so", "init_crypto", "finalize_crypto"},
}};

std::string library_element(const std::string& dir, const Plugin& plugin) {
  return std::string("<Library path=\"") + xml_escape(dir + "/" + plugin.library) + "\" initFunction=\"" +
         plugin.init + "\" finalizeFunction=\"" + plugin.finalize + "\"/>";
}

std::string file_element(const char* name, const std::string& path) {
  return std::string("<") + name + ">" + xml_escape("file:" + path) + "</" + name + ">";
}

}  // namespace

std::string security_plugin_dir(const DdsSecurityConfig& config) {
  if (!config.plugin_dir.empty()) return config.plugin_dir;
  return ROBOSTRAL_DDS_SECURITY_PLUGIN_DIR;
}

Status check_security_plugins(const DdsSecurityConfig& config) {
  const std::string dir = security_plugin_dir(config);
  if (dir.empty()) {
    return Status(StatusCode::kNotFound,
                  "DDS Security: this build found no Cyclone DDS Security plugins (libdds_security_auth.so); "
                  "set dds.security.plugin_dir to the folder that holds them");
  }
  for (const Plugin& plugin : kPlugins) {
    const std::string path = dir + "/" + plugin.library;
    if (access(path.c_str(), R_OK) != 0) {
      return Status(StatusCode::kNotFound,
                    "DDS Security: no " + path +
                        " (Debian: apt-get install libddsc0debian; elsewhere set dds.security.plugin_dir)");
    }
  }
  return Status::ok();
}

std::string security_xml(const DdsSecurityConfig& config) {
  const std::string dir = security_plugin_dir(config);
  std::string xml = "<Security><Authentication>" + library_element(dir, kPlugins[0]);
  xml += file_element("IdentityCertificate", config.identity_certificate);
  xml += file_element("IdentityCA", config.identity_ca);
  xml += file_element("PrivateKey", config.private_key);
  if (!config.password.empty()) xml += "<Password>" + xml_escape(config.password) + "</Password>";
  xml += "</Authentication><AccessControl>" + library_element(dir, kPlugins[1]);
  xml += file_element("Governance", config.governance);
  xml += file_element("PermissionsCA", config.permissions_ca);
  xml += file_element("Permissions", config.permissions);
  xml +=
      "</AccessControl><Cryptographic>" + library_element(dir, kPlugins[2]) + "</Cryptographic></Security>";
  return xml;
}

}  // namespace robostral::dds
