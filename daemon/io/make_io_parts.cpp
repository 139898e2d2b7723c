#include "daemon/io/make_io_parts.hpp"

namespace robostral {

Result<std::vector<std::unique_ptr<IoPart>>> make_io_parts(const DaemonConfig& /*config*/,
                                                           Runtime& /*runtime*/,
                                                           dds::Participant* /*participant*/) {
  std::vector<std::unique_ptr<IoPart>> parts;
  return parts;
}

}  // namespace robostral
