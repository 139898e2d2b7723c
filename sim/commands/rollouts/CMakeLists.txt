# sim/commands/rollouts: `robostral-sim rollouts`, groups of teleport rollouts of a served VLM for
# reinforcement learning (docs/rl.md): the sampling transport, the records, rewards and advantages,
# the shard's run. A library of its own so the tests reach its parts; the command is rollouts_command.
robostral_library(robostral_sim_rollouts
  SOURCES group_advantage.cpp sampling_transport.cpp rollout_record.cpp rollout_run.cpp
  PUBLIC robostral_sim_vlm_run robostral_sim_dataset robostral_sim_report nlohmann_json::nlohmann_json)
