# sim/: all of the simulation (docs/simulation.md). Sub-folders in dependency order, each using only
# those above it. The first six know nothing of the daemon; the daemon itself links only robot/
# (platform.type sim) and, in robostral-navd, mode/ through daemon/simulation/simulation_mode.hpp.
add_subdirectory(world)          # scenes, grid, path finder, collisions, episodes, metrics
add_subdirectory(robot)          # the simulated robot behind the Platform interface
add_subdirectory(render)         # the rendered camera and the evaluator's drawings
add_subdirectory(expert)         # the ground-truth labeller that stands in for the VLM
add_subdirectory(expert_server)  # that expert behind the OpenAI-compatible chat API
add_subdirectory(report)         # episode results and their report files
# From here on the simulation uses the daemon's configuration and runtime.
add_subdirectory(config)         # the configured robot as the simulator's, and back
add_subdirectory(episode_run)    # one episode with the whole runtime in simulated time
add_subdirectory(vlm_run)        # teleport episodes with a served VLM through the daemon's planner
add_subdirectory(mode)           # the daemon's simulation mode (simulation.enabled)
add_subdirectory(commands)       # robostral-sim: eval, episodes, soak, dataset, rollouts
