// libFuzzer target: the daemon's configuration loader on arbitrary text. It must return a
// configuration or an error naming where the text went wrong — never crash or throw.
#include <cstddef>
#include <cstdint>
#include <string>

#include "daemon/config/daemon_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const robostral::Result<robostral::DaemonConfig> config = robostral::parse_config(text, "fuzz.yaml");
  if (!config && config.status().message().rfind("fuzz.yaml", 0) != 0) __builtin_trap();
  return 0;
}
