# sim/episode_run: one episode with the whole runtime on the simulated robot in simulated time
# (the evaluator's full mode).
robostral_library(robostral_sim_episode_run
  SOURCES episode_runner.cpp timed_policy.cpp measured_transport.cpp
  PUBLIC robostral_sim_report robostral_sim_config robostral_sim_expert_server robostral_sim_robot
         robostral_runtime robostral_recording_part)
