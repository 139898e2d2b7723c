#include "daemon/config/sections.hpp"

namespace robostral::config {

void read_simulation(ConfigNode& node, SimulationConfig& out) {
  node.read("enabled", out.enabled);
  node.read("scene", out.scene);
  node.read("episodes", out.episodes);
  node.read("seed", out.seed, 0);
  node.read("out_dir", out.out_dir);
  node.read("time_limit_s", out.time_limit_s, 1.0, 86400.0);
  node.read("expert_latency_s", out.expert_latency_s, 0.0, 60.0);
  node.read("max_displacement_m", out.max_displacement_m, 0.1, 20.0);
  node.read("reach_radius_fraction", out.reach_radius_fraction, 0.0, 3.0);
  node.read("fault_topic", out.fault_topic);
}

}  // namespace robostral::config
