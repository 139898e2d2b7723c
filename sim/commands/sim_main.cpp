// robostral-sim: the simulation's command-line tool — evaluation, episode sets, the daemon's soak,
// training data sets, rollouts for reinforcement learning. Each subcommand is a file (or a folder) of
// sim/commands with an add_<name>_command and a run_<name>, registered here.
#include <CLI/CLI.hpp>

#include "daemon/service/command_line.hpp"
#include "sim/commands/dataset/dataset_command.hpp"
#include "sim/commands/episodes_command.hpp"
#include "sim/commands/eval_command.hpp"
#include "sim/commands/rollouts_command.hpp"
#include "sim/commands/soak/soak_command.hpp"

int main(int argc, char** argv) {
  namespace sim = robostral::sim;
  CLI::App app{
      "robostral-sim: Robostral Navigate in simulation (evaluation, episode sets, soak, data sets, "
      "rollouts)"};
  app.require_subcommand(1);
  sim::EvalOptions eval;
  CLI::App* eval_cmd = sim::add_eval_command(app, eval);
  sim::EpisodesOptions episodes;
  CLI::App* episodes_cmd = sim::add_episodes_command(app, episodes);
  sim::SoakOptions soak;
  CLI::App* soak_cmd = sim::add_soak_command(app, soak);
  sim::DatasetOptions dataset;
  CLI::App* dataset_cmd = sim::add_dataset_command(app, dataset);
  sim::RolloutsOptions rollouts;
  CLI::App* rollouts_cmd = sim::add_rollouts_command(app, rollouts);
  robostral::CommonOptions common;
  robostral::add_common_options(app, "robostral-sim", common);
  if (const auto code = robostral::parse_command_line(app, common, argc, argv)) return *code;
  if (eval_cmd->parsed()) return sim::run_eval(eval);
  if (episodes_cmd->parsed()) return sim::run_episodes(episodes);
  if (soak_cmd->parsed()) return sim::run_soak(soak);
  if (dataset_cmd->parsed()) return sim::run_dataset(dataset);
  if (rollouts_cmd->parsed()) return sim::run_rollouts(rollouts);
  return 0;
}
