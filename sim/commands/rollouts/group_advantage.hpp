// The reinforcement-learning signal of `robostral-sim rollouts` (docs/rl.md, "Rollout format"): a
// rollout's reward from its final geodesic distance to the goal, and the group-relative advantage
// of each rollout among the G rollouts of one episode.
#pragma once

#include <vector>

namespace robostral::sim::rollouts {

// The ε under the group's standard deviation.
inline constexpr double kAdvantageEpsilon = 1e-6;

// −max(2, d): d the final geodesic distance to the goal in metres; every ending within 2 m of the
// goal earns the same, −2.
double rollout_reward(double distance_to_goal_m);

// (reward − the group's mean) / (the group's standard deviation + ε) per rollout, the standard
// deviation the population one (the sum of squares divided by G). A group whose rewards are all
// equal (G = 1 among them) gets advantage 0 for every rollout: it says nothing about which is better.
std::vector<double> group_advantages(const std::vector<double>& rewards, double epsilon = kAdvantageEpsilon);

}  // namespace robostral::sim::rollouts
