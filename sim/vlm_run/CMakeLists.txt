# sim/vlm_run: episodes with a served VLM in the expert's place, through the daemon's own planner
# (robostral-sim eval --vlm in teleport mode, robostral-sim rollouts).
robostral_library(robostral_sim_vlm_run
  SOURCES served_vlm.cpp planner_driver.cpp vlm_teleport_episode.cpp
  PUBLIC robostral_sim_report robostral_sim_config robostral_sim_render robostral_sim_expert robostral_planner
  PRIVATE spdlog::spdlog)
