# unit tests for sim/commands (the command's own source, without robostral-sim's main)
robostral_test(NAME eval_options_test SOURCES eval_options_test.cpp ${PROJECT_SOURCE_DIR}/sim/commands/eval_command.cpp
               LIBS robostral_sim_episode_run robostral_sim_vlm_run CLI11::CLI11 LABEL unit)
# robostral-sim dataset policy: its parts (sim/commands/dataset)
add_subdirectory(dataset)
# robostral-sim rollouts: its parts (sim/commands/rollouts)
add_subdirectory(rollouts)
