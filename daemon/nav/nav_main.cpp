// robostral-nav: the command-line tool. `eval` runs the simulated evaluation.
#include <CLI/CLI.hpp>

#include "daemon/nav/api_commands.hpp"
#include "daemon/nav/episodes_command.hpp"
#include "daemon/nav/eval_command.hpp"
#include "daemon/nav/replay_command.hpp"
#include "daemon/nav/soak_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"robostral-nav: Robostral Navigate command-line tool"};
  app.require_subcommand(1);
  robostral::EvalOptions eval;
  CLI::App* eval_cmd =
      app.add_subcommand("eval", "Evaluate navigation in simulation (teleport and/or full runtime)");
  eval_cmd
      ->add_option("--episodes", eval.episodes,
                   "An episode file (JSON lines), or a number of episodes to sample")
      ->required();
  eval_cmd->add_option("--scene", eval.scene,
                       "Shipped scene for sampled episodes (apartment, office_corridor, connected_rooms)");
  eval_cmd->add_option("--seed", eval.seed, "Seed of the episode sampler");
  eval_cmd->add_option("--mode", eval.mode, "teleport, full or both");
  eval_cmd->add_option("--config", eval.config_path,
                       "Daemon configuration to evaluate (controller, policy, planner)");
  eval_cmd->add_option("--out", eval.out_dir, "Folder for the per-episode results");
  eval_cmd->add_option("--vlm-latency", eval.vlm_latency_s,
                       "Modelled VLM latency per call, seconds (full mode)");
  eval_cmd->add_option("--time-limit", eval.time_limit_s, "Simulated seconds before an episode is cut off");
  eval_cmd->add_option("--record", eval.record_dir,
                       "Full mode: record each episode as MCAP files into this folder (see `replay`)");
  robostral::EpisodesOptions episodes;
  CLI::App* episodes_cmd = app.add_subcommand(
      "episodes", "Write an episode set for the daemon's simulation, or list one's instructions");
  episodes_cmd->add_option("--scene", episodes.scene, "Shipped scene or scene file");
  episodes_cmd->add_option("--count", episodes.count, "Episodes to sample");
  episodes_cmd->add_option("--seed", episodes.seed, "Seed of the episode sampler");
  episodes_cmd->add_option("--config", episodes.config_path, "Daemon configuration whose robot drives them");
  episodes_cmd->add_option("--out", episodes.out, "Episode file to write");
  episodes_cmd
      ->add_option("--list", episodes.list, "Print the instructions of this episode file, one per line")
      ->check(CLI::ExistingFile);
  robostral::ReplayOptions replay;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay",
      "Re-run a recording's VLM answers through policy and controller; exit 1 where the result differs");
  replay_cmd->add_option("files", replay.files, "The recording's MCAP files, in order")
      ->required()
      ->check(CLI::ExistingFile);
  robostral::nav::ApiCommandOptions api;  // instruct, cancel, estop, release, teleop, status, top
  robostral::nav::add_api_commands(app, api);
  robostral::nav::SoakOptions soak;
  CLI::App* soak_cmd = robostral::nav::add_soak_command(app, soak);
  CLI11_PARSE(app, argc, argv);
  if (eval_cmd->parsed()) return robostral::run_eval(eval);
  if (episodes_cmd->parsed()) return robostral::run_episodes(episodes);
  if (replay_cmd->parsed()) return robostral::run_replay(replay);
  if (soak_cmd->parsed()) return robostral::nav::run_soak(soak);
  if (const int code = robostral::nav::run_api_command(api); code >= 0) return code;
  return 0;
}
