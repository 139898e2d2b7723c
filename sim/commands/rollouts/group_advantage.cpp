// Rewards and group-relative advantages (sim/commands/rollouts/group_advantage.hpp).
#include "sim/commands/rollouts/group_advantage.hpp"

#include <algorithm>
#include <cmath>

namespace robostral::sim::rollouts {

double rollout_reward(double distance_to_goal_m) {
  return -std::max(2.0, distance_to_goal_m);
}

std::vector<double> group_advantages(const std::vector<double>& rewards, double epsilon) {
  std::vector<double> out(rewards.size(), 0.0);
  if (rewards.empty()) return out;
  // Exactly 0 for equal rewards, which a computed mean (rounded) would not promise.
  if (std::all_of(rewards.begin(), rewards.end(), [&](double r) { return r == rewards.front(); })) return out;
  const auto n = static_cast<double>(rewards.size());
  double mean = 0.0;
  for (const double r : rewards) mean += r;
  mean /= n;
  double squares = 0.0;
  for (const double r : rewards) squares += (r - mean) * (r - mean);
  const double std_dev = std::sqrt(squares / n);
  for (std::size_t i = 0; i < rewards.size(); ++i) out[i] = (rewards[i] - mean) / (std_dev + epsilon);
  return out;
}

}  // namespace robostral::sim::rollouts
