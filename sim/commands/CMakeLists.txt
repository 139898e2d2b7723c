# sim/commands: robostral-sim, the simulation's command-line tool. One file (or folder) per
# subcommand, registered in sim_main.cpp: eval, episodes, soak, dataset, rollouts.
add_subdirectory(dataset)
add_subdirectory(rollouts)
# eval and episodes as a library: their tests run the commands' own code, compiled once.
robostral_library(robostral_sim_eval_commands
  SOURCES eval_command.cpp episodes_command.cpp
  PUBLIC robostral_sim_episode_run robostral_sim_vlm_run CLI11::CLI11)
robostral_executable(robostral-sim sim_main.cpp rollouts_command.cpp
                                   soak/soak_command.cpp soak/soak_setup.cpp soak/soak_run.cpp
                                   soak/soak_episodes.cpp soak/soak_fault_cycle.cpp soak/soak_daemon_view.cpp soak/soak_figures.cpp
                                   soak/soak_faults.cpp soak/navd_child.cpp soak/soak_report.cpp)
target_link_libraries(robostral-sim PRIVATE robostral_sim_eval_commands robostral_sim_episode_run robostral_sim_dataset robostral_sim_rollouts robostral_api_client robostral_daemon_service
                                            CLI11::CLI11
                                            nlohmann_json::nlohmann_json)
# Beside robostral-navd's build folder, not in it: the soak finds the daemon next to itself when
# installed (both in bin/), and in the build tree by the path given here.
set_target_properties(robostral-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim)
target_compile_definitions(robostral-sim PRIVATE ROBOSTRAL_BUILD_TREE_NAVD="$<TARGET_FILE:robostral-navd>")
add_dependencies(robostral-sim robostral-navd)
if(ROBOSTRAL_SIMULATOR)  # without, its soak would find a daemon that refuses simulation
  install(TARGETS robostral-sim RUNTIME DESTINATION bin COMPONENT tools)
endif()
