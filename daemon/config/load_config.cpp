#include <fstream>
#include <memory>
#include <sstream>

#include "daemon/config/daemon_config.hpp"
#include "daemon/config/sections.hpp"

namespace robostral {
namespace {

template <typename Section>
void read_section(config::ConfigNode& root, std::string_view key, Section& out,
                  void (*reader)(config::ConfigNode&, Section&)) {
  config::ConfigNode node = root.child(key);
  reader(node, out);
  node.finish();
}

}  // namespace

Result<DaemonConfig> parse_config(const std::string& yaml_text, const std::string& source_name) {
  auto file = std::make_shared<const std::string>(source_name);
  try {
    YAML::Node document = YAML::Load(yaml_text);
    config::ConfigNode root(document, file, "");
    DaemonConfig out;
    read_section(root, "platform", out.platform, config::read_platform);
    read_section(root, "camera", out.camera, config::read_camera);
    read_section(root, "planner", out.planner, config::read_planner);
    read_section(root, "policy", out.policy, config::read_policy);
    read_section(root, "controller", out.controller, config::read_controller);
    read_section(root, "dds", out.dds, config::read_dds);
    read_section(root, "rt", out.rt, config::read_rt);
    read_section(root, "recording", out.recording, config::read_recording);
    read_section(root, "api", out.api, config::read_api);
    read_section(root, "simulation", out.simulation, config::read_simulation);
    root.finish();
    config::resolve_camera_topic(out.platform, out.camera);
    return out;
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own message repeats the position; keep only its description.
    return Status(StatusCode::kParseError, source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                                               std::to_string(e.mark.column + 1) +
                                               ": invalid YAML: " + e.msg);
  } catch (const config::ConfigError& e) {
    return Status(StatusCode::kInvalidArgument, e.what());
  }
}

Result<DaemonConfig> load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return Status(StatusCode::kNotFound,
                  path + ": cannot open configuration file (does it exist and is it readable?)");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), path);
}

}  // namespace robostral
