// The DDS participant: one per domain and process. It creates the Cyclone domain from DdsConfig
// (interface, multicast, peers, DDS Security) and owns every entity created under it; deleting it
// deletes them.
#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>

#include "core/status.hpp"
#include "drivers/dds/dds_config.hpp"

namespace robostral::dds {

class Participant {
 public:
  // Creates the domain (with the configuration XML) and the participant. Fails when the domain id
  // is unusable, when this process already created that domain, or when Cyclone refuses the
  // configuration (an interface that does not exist, for instance), or, with config.security, when
  // the security plugins are missing or refuse the participant's certificate or permissions.
  static Result<std::unique_ptr<Participant>> open(const DdsConfig& config);

  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_; }
  int domain_id() const { return domain_id_; }

 private:
  Participant(dds_entity_t domain, dds_entity_t participant, int domain_id)
      : domain_(domain), participant_(participant), domain_id_(domain_id) {}

  dds_entity_t domain_;
  dds_entity_t participant_;
  int domain_id_;
};

// "what failed: <Cyclone's reason>" for a negative DDS return code.
std::string dds_error(const char* what, dds_return_t code);

}  // namespace robostral::dds
