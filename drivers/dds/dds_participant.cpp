#include "drivers/dds/dds_participant.hpp"

#include "drivers/dds/cyclone_security.hpp"
#include "drivers/dds/cyclone_xml.hpp"

namespace robostral::dds {

std::string dds_error(const char* what, dds_return_t code) {
  return std::string(what) + ": " + dds_strretcode(code);
}

Result<std::unique_ptr<Participant>> Participant::open(const DdsConfig& config) {
  const int domain_id = resolve_domain_id(config.domain_id);
  if (domain_id < 0) {
    return Status(
        StatusCode::kInvalidArgument,
        "dds.domain_id: " + std::to_string(config.domain_id) +
            " (or ROS_DOMAIN_ID) is not a DDS domain id in 0..232; set dds.domain_id or fix ROS_DOMAIN_ID");
  }
  if (config.security.enabled()) {
    if (Status s = check_security_plugins(config.security); !s) return s;
  }
  const std::string xml = cyclone_xml(config);
  const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(domain_id), xml.c_str());
  if (domain < 0) {
    const std::string where = "DDS domain " + std::to_string(domain_id) +
                              (config.interface.empty() ? "" : " on interface '" + config.interface + "'");
    if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) {
      return Status(
          StatusCode::kInvalidArgument,
          where + " already exists in this process: create one Participant per domain and share it");
    }
    return Status(StatusCode::kUnavailable,
                  dds_error(("cannot create " + where).c_str(), domain) +
                      "; check dds.interface names an interface that is up (ip link)");
  }
  const dds_entity_t participant =
      dds_create_participant(static_cast<dds_domainid_t>(domain_id), nullptr, nullptr);
  if (participant < 0 && config.security.enabled()) {
    dds_delete(domain);
    // Cyclone's own log line (stderr) says which check failed; the return code does not.
    return Status(
        StatusCode::kInvalidArgument,
        dds_error(
            ("DDS Security refused this participant on DDS domain " + std::to_string(domain_id)).c_str(),
            participant) +
            "; check dds.security: the certificate must be signed by identity_ca and match "
            "private_key, governance and permissions signed by permissions_ca, the permissions' "
            "subject_name equal to the certificate's subject, all still valid and covering this "
            "domain (scripts/dds-security-certs makes a consistent set)");
  }
  if (participant < 0) {
    dds_delete(domain);
    return Status(
        StatusCode::kUnavailable,
        dds_error(("cannot create a participant on DDS domain " + std::to_string(domain_id)).c_str(),
                  participant));
  }
  return std::unique_ptr<Participant>(new Participant(domain, participant, domain_id));
}

Participant::~Participant() {
  // Deleting the domain deletes the participant and everything under it.
  dds_delete(domain_);
}

}  // namespace robostral::dds
