// The io thread's parts the configuration asks for, built in one place.
#pragma once

#include <memory>
#include <vector>

#include "core/status.hpp"
#include "daemon/config/daemon_config.hpp"
#include "daemon/io/io_part.hpp"
#include "daemon/runtime/runtime.hpp"
#include "drivers/dds/dds_participant.hpp"

namespace robostral {

// participant is null when the daemon runs without DDS.
Result<std::vector<std::unique_ptr<IoPart>>> make_io_parts(const DaemonConfig& config, Runtime& runtime,
                                                           dds::Participant* participant);

}  // namespace robostral
