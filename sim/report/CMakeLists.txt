# sim/report: an episode's result, the trace that fills it while it runs, and the report files
# (JSON lines, top-down maps, the summary plot and table).
robostral_library(robostral_sim_report
  SOURCES episode_report.cpp vlm_calls.cpp
  PUBLIC robostral_sim_render robostral_sim_expert robostral_planner nlohmann_json::nlohmann_json)
